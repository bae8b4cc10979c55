// Accuracy of the fixed-point sin/cos against double: <= 2 LSB from the exactly-rounded result.
//
// sin(Q16)/cos(Q16): exhaustive, every one of the 2^32 raw inputs (rails, 0, +-1 LSB, every
// multiple of pi/2 and the 10430 turns of the range included), in 16 shards so each test
// stays at a few seconds and ctest can run them side by side.
// sin(BinAngle)/cos(BinAngle): exhaustive over the first quadrant, counts [0, 2^30], which
// is every input the polynomial ever sees (the rest of the turn is folded onto it exactly,
// checked below and in fixed_math_property_test.cpp), plus 2^24 random counts over the
// whole turn and the quadrant boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "firmware/math/angle.hpp"
#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::BinAngle;
using mht::Q16;
using mht_test::ErrorStats;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kRawPerUnit = 65536.0;

// sin and cos of index * step for a sweep over consecutive indices, by angle addition:
// libm at each block start, tabulated sin/cos of the offset within the block. The error is
// a few 1e-16, eleven orders below one LSB (1.5e-5), and it is 3x faster than libm per point.
class SinCosSweep {
public:
    explicit SinCosSweep(double step) : step_(step) {
        for (int k = 0; k < kBlock; ++k) {
            sin_offset_[k] = std::sin(k * step);
            cos_offset_[k] = std::cos(k * step);
        }
    }
    void at(int64_t index, double* s, double* c) {
        const int64_t block = index >> kBlockBits;  // floor, also for negative indices
        if (block != block_) {
            block_ = block;
            const double base = static_cast<double>(block * kBlock) * step_;
            sin_base_ = std::sin(base);
            cos_base_ = std::cos(base);
        }
        const auto k = static_cast<int>(index & (kBlock - 1));
        *s = sin_base_ * cos_offset_[k] + cos_base_ * sin_offset_[k];
        *c = cos_base_ * cos_offset_[k] - sin_base_ * sin_offset_[k];
    }

private:
    static constexpr int kBlockBits = 12;
    static constexpr int kBlock = 1 << kBlockBits;
    double step_;
    double sin_offset_[kBlock];
    double cos_offset_[kBlock];
    int64_t block_ = INT64_MIN;
    double sin_base_ = 0.0;
    double cos_base_ = 0.0;
};

int32_t to_int32(uint32_t u) {
    return u >= 0x80000000u ? static_cast<int32_t>(u - 0x80000000u) + INT32_MIN
                            : static_cast<int32_t>(u);
}

constexpr uint32_t kRadianShards = 16;

}  // namespace

class SinCosRadiansExhaustive : public ::testing::TestWithParam<uint32_t> {};

// Shard i covers raw inputs [i, i+1) * 2^28 read as two's complement.
TEST_P(SinCosRadiansExhaustive, WithinTwoLsbOfExactlyRounded) {
    const uint32_t shard = GetParam();
    const uint32_t first = shard << 28;
    const uint32_t count = 1u << 28;
    static SinCosSweep sweep(1.0 / kRawPerUnit);
    ErrorStats sin_err, cos_err;
    for (uint32_t i = 0; i < count; i += mht_test::kExhaustiveStride) {
        const int32_t raw = to_int32(first + i);
        double s, c;
        sweep.at(raw, &s, &c);
        const Q16 x = Q16::from_raw(raw);
        sin_err.add(mht::sin(x).raw(), s * kRawPerUnit, raw);
        cos_err.add(mht::cos(x).raw(), c * kRawPerUnit, raw);
    }
    sin_err.report("sin(Q16) shard");
    cos_err.report("cos(Q16) shard");
    EXPECT_LE(sin_err.max_rounded, 2) << "at raw " << sin_err.worst_rounded.a;
    EXPECT_LE(cos_err.max_rounded, 2) << "at raw " << cos_err.worst_rounded.a;
}

INSTANTIATE_TEST_SUITE_P(Shards, SinCosRadiansExhaustive, ::testing::Range(0u, kRadianShards));

class SinCosBinAngleQuadrant : public ::testing::TestWithParam<uint32_t> {};

// Every count of the first quadrant, [0, 2^30], in 4 shards (the last one includes 2^30).
TEST_P(SinCosBinAngleQuadrant, WithinTwoLsbOfExactlyRounded) {
    const uint32_t shard = GetParam();
    const uint32_t first = shard << 28;
    const uint32_t count = (1u << 28) + (shard == 3 ? 1u : 0u);
    static SinCosSweep sweep(kTwoPi / 4294967296.0);
    ErrorStats sin_err, cos_err;
    for (uint32_t i = 0; i < count; i += mht_test::kExhaustiveStride) {
        const uint32_t counts = first + i;
        double s, c;
        sweep.at(counts, &s, &c);
        const BinAngle a = BinAngle::from_counts(counts);
        sin_err.add(mht::sin(a).raw(), s * kRawPerUnit, counts);
        cos_err.add(mht::cos(a).raw(), c * kRawPerUnit, counts);
    }
    sin_err.report("sin(BinAngle) quadrant shard");
    cos_err.report("cos(BinAngle) quadrant shard");
    EXPECT_LE(sin_err.max_rounded, 2) << "at counts " << sin_err.worst_rounded.a;
    EXPECT_LE(cos_err.max_rounded, 2) << "at counts " << cos_err.worst_rounded.a;
}

INSTANTIATE_TEST_SUITE_P(Shards, SinCosBinAngleQuadrant, ::testing::Range(0u, 4u));

TEST(SinCosBinAngle, RandomCountsOverTheWholeTurn) {
    std::mt19937 rng(20261212);
    std::uniform_int_distribution<uint32_t> any;
    ErrorStats sin_err, cos_err;
    auto check = [&](uint32_t counts) {
        const double angle = static_cast<double>(counts) * (kTwoPi / 4294967296.0);
        const BinAngle a = BinAngle::from_counts(counts);
        sin_err.add(mht::sin(a).raw(), std::sin(angle) * kRawPerUnit, counts);
        cos_err.add(mht::cos(a).raw(), std::cos(angle) * kRawPerUnit, counts);
    };
    // Quadrant boundaries and their neighbours, then random counts.
    for (uint32_t q = 0; q < 4; ++q)
        for (uint32_t d = 0; d < 64; ++d) {
            check((q << 30) + d);
            check((q << 30) - d);
        }
    const int n = mht_test::kSanitized ? (1 << 18) : (1 << 24);
    for (int i = 0; i < n; ++i) check(any(rng));
    sin_err.report("sin(BinAngle) random");
    cos_err.report("cos(BinAngle) random");
    EXPECT_LE(sin_err.max_rounded, 2) << "at counts " << sin_err.worst_rounded.a;
    EXPECT_LE(cos_err.max_rounded, 2) << "at counts " << cos_err.worst_rounded.a;
}

// The exact values at the quadrant points: the contract says 2 LSB, these need 0.
TEST(SinCosBinAngle, QuadrantPointsAreExact) {
    const int32_t one = Q16::kOneRaw;
    const int32_t expected_sin[4] = {0, one, 0, -one};
    for (uint32_t q = 0; q < 4; ++q) {
        const BinAngle a = BinAngle::from_counts(q << 30);
        EXPECT_EQ(mht::sin(a).raw(), expected_sin[q]) << "quadrant " << q;
        EXPECT_EQ(mht::cos(a).raw(), expected_sin[(q + 1) % 4]) << "quadrant " << q;
    }
    EXPECT_EQ(mht::sin(Q16::zero()).raw(), 0);
    EXPECT_EQ(mht::cos(Q16::zero()).raw(), one);
}
