// Accuracy of the fixed-point acos against double: <= 4 LSB from the exactly-rounded result.
//
// Exhaustive over all 2^32 inputs: the 131073 raw values in [-1, 1] against std::acos, and
// every raw value outside, which the clamped domain must map to exactly acos(+-1) = 0 or pi.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::Q16;
using mht_test::ErrorStats;

namespace {
constexpr int32_t kOne = Q16::kOneRaw;
constexpr int32_t kPiRaw = 205887;  // round(pi * 2^16)
}  // namespace

TEST(AcosAccuracy, EveryInputInTheDomain) {
    ErrorStats stats;
    ErrorStats near_ends;  // |x| > 1 - 2^-8: the steep ends, where acos' = 1/sqrt(1-x^2) is big
    for (int32_t raw = -kOne; raw <= kOne; ++raw) {
        const int32_t got = mht::acos(Q16::from_raw(raw)).raw();
        const double exact = std::acos(static_cast<double>(raw) / 65536.0) * 65536.0;
        stats.add(got, exact, raw);
        if (raw > kOne - 256 || raw < -kOne + 256) near_ends.add(got, exact, raw);
    }
    stats.report("acos over [-1, 1]");
    near_ends.report("acos with |x| > 1 - 2^-8");
    EXPECT_EQ(stats.points, 131073u);
    EXPECT_LE(stats.max_rounded, 4) << "at raw " << stats.worst_rounded.a;
}

TEST(AcosAccuracy, EndsAndClampedDomainAreExact) {
    EXPECT_EQ(mht::acos(Q16::one()).raw(), 0);
    EXPECT_EQ(mht::acos(-Q16::one()).raw(), kPiRaw);
    EXPECT_EQ(mht::acos(Q16::zero()).raw(), 102944);               // round(pi/2 * 2^16)
    EXPECT_EQ(mht::acos(Q16::from_raw(kOne + 1)).raw(), 0);        // acos(1 + 1 LSB)
    EXPECT_EQ(mht::acos(Q16::from_raw(-kOne - 1)).raw(), kPiRaw);  // acos(-1 - 1 LSB)
    EXPECT_EQ(mht::acos(Q16::max()).raw(), 0);
    EXPECT_EQ(mht::acos(Q16::min()).raw(), kPiRaw);
    // acos(1 - 1 LSB) = sqrt(2^-15) (1 + ...) = 362.04 LSB: the steepest point of the domain.
    EXPECT_NEAR(mht::acos(Q16::from_raw(kOne - 1)).raw(), 362.04, 1.0);
}

class AcosClampedExhaustive : public ::testing::TestWithParam<uint32_t> {};

// Every raw value outside [-1, 1], in 4 shards of 2^30 (read as two's complement).
TEST_P(AcosClampedExhaustive, OutsideTheDomainIsExactlyZeroOrPi) {
    const uint32_t first = GetParam() << 30;
    uint64_t checked = 0, wrong = 0;
    int64_t first_wrong = 0;
    for (uint32_t i = 0; i < (1u << 30); i += mht_test::kExhaustiveStride) {
        const uint32_t u = first + i;
        const int32_t raw = u >= 0x80000000u ? static_cast<int32_t>(u - 0x80000000u) + INT32_MIN
                                             : static_cast<int32_t>(u);
        if (raw >= -kOne && raw <= kOne) continue;  // the domain proper, tested above
        ++checked;
        const int32_t expected = raw > 0 ? 0 : kPiRaw;
        if (mht::acos(Q16::from_raw(raw)).raw() != expected && wrong++ == 0) first_wrong = raw;
    }
    std::printf("acos clamped shard %u: %llu inputs outside [-1, 1], %llu wrong\n", GetParam(),
                static_cast<unsigned long long>(checked), static_cast<unsigned long long>(wrong));
    EXPECT_GT(checked, 0u);
    EXPECT_EQ(wrong, 0u) << "first at raw " << first_wrong;
}

INSTANTIATE_TEST_SUITE_P(Shards, AcosClampedExhaustive, ::testing::Range(0u, 4u));
