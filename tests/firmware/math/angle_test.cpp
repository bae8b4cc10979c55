// BinAngle: conversions from and to Q16 radians, wrapping arithmetic, the signed view.
//
// from_radians is checked against a 96-bit reference of 2^16/(2 pi) (exact to 2^-46 count),
// on the rails, a dense sweep and 2^24 random raws. (It is also exercised on all 2^32 inputs
// by the exhaustive sin/cos(Q16) test, where any reduction error above ~1e-6 rad shows.)
#include "firmware/math/angle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::BinAngle;
using mht::Q16;

namespace {

// round(2^80 / (2 pi)): counts per raw unit in Q64, 78 bits (computed with 80-digit pi).
const unsigned __int128 kCountsPerRawQ64 =
    (static_cast<unsigned __int128>(0x28beu) << 64) | 0x60db9391054a7f0aull;

// Signed distance, in counts, from from_radians(raw) to the exact raw * 2^16 / (2 pi)
// modulo one turn.
double reduction_error_counts(int32_t raw) {
    const bool negative = raw < 0;
    const auto mag = static_cast<unsigned __int128>(negative ? -int64_t{raw} : int64_t{raw});
    const unsigned __int128 exact = mag * kCountsPerRawQ64;  // counts in Q64, < 2^110
    const auto whole = static_cast<uint32_t>(exact >> 64);   // counts mod 2^32
    const double frac = static_cast<double>(static_cast<uint64_t>(exact)) / 18446744073709551616.0;
    // Exact counts of |raw| are whole + frac; of raw, the negation (mod 2^32).
    const uint32_t got = BinAngle::from_radians(Q16::from_raw(raw)).counts();
    const uint32_t got_mag = negative ? 0u - got : got;
    const auto diff = static_cast<int32_t>(got_mag - whole);  // small: wraps are harmless
    return negative ? -(static_cast<double>(diff) - frac) : static_cast<double>(diff) - frac;
}

}  // namespace

TEST(BinAngle, FromRadiansWithinThreeQuartersOfACount) {
    double worst = 0.0;
    int32_t worst_raw = 0;
    auto check = [&](int32_t raw) {
        const double e = std::fabs(reduction_error_counts(raw));
        if (e > worst) {
            worst = e;
            worst_raw = raw;
        }
    };
    for (int32_t raw : {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX - 1, INT32_MAX}) check(raw);
    for (int32_t raw = -(1 << 20); raw <= (1 << 20); ++raw) check(raw);
    std::mt19937 rng(5);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    for (int i = 0; i < (mht_test::kSanitized ? (1 << 18) : (1 << 24)); ++i) check(any(rng));
    std::printf("from_radians: max reduction error %.4f counts (%.2e rad) at raw %d\n", worst,
                worst * 6.283185307179586 / 4294967296.0, worst_raw);
    EXPECT_LE(worst, 0.75) << "at raw " << worst_raw;
}

TEST(BinAngle, FromRadiansOfMultiplesOfHalfPi) {
    // raw of k pi/2 is rounded to the Q16 grid, so the counts sit within
    // 0.5 LSB * 2^16/(2 pi) = 5215 counts (plus one) of k * 2^30.
    const double half_pi = std::acos(-1.0) / 2.0;
    for (int k = -8; k <= 8; ++k) {
        const Q16 x = Q16::from_double(k * half_pi);
        const uint32_t counts = BinAngle::from_radians(x).counts();
        const auto off = static_cast<int32_t>(counts - static_cast<uint32_t>(k) * (1u << 30));
        EXPECT_LE(std::abs(off), 5216) << "k = " << k;
    }
}

TEST(BinAngle, ToRadiansIsExactlyRoundedOverRandomAndEdgeCounts) {
    mht_test::ErrorStats stats;
    auto check = [&](uint32_t c) {
        const BinAngle a = BinAngle::from_counts(c);
        stats.add(a.to_radians().raw(), a.to_radians_double() * 65536.0, c);
    };
    for (uint32_t q = 0; q < 4; ++q)
        for (uint32_t d = 0; d < 256; ++d) {
            check((q << 30) + d);
            check((q << 30) - d);
        }
    std::mt19937 rng(6);
    std::uniform_int_distribution<uint32_t> any;
    for (int i = 0; i < (mht_test::kSanitized ? (1 << 18) : (1 << 24)); ++i) check(any(rng));
    stats.report("to_radians");
    EXPECT_LE(stats.max_real, 0.5001);
    EXPECT_LE(stats.max_rounded, 1);  // 1 only on a near-tie of the 2 pi constant
    EXPECT_EQ(BinAngle::from_counts(1u << 31).to_radians().raw(), -205887);  // -pi
    EXPECT_EQ(BinAngle::from_counts(0).to_radians().raw(), 0);
}

// Every Q16 angle in (-pi, pi) survives the trip through counts unchanged: one count is
// 1e-4 LSB, far below the half LSB that would flip the rounding.
TEST(BinAngle, RoundTripOfEveryPrincipalAngle) {
    int64_t mismatches = 0, first = 0;
    for (int32_t raw = -205887; raw <= 205887; ++raw) {
        const Q16 x = Q16::from_raw(raw);
        if (BinAngle::from_radians(x).to_radians() != x && mismatches++ == 0) first = raw;
    }
    EXPECT_EQ(mismatches, 0) << "first at raw " << first;
}

TEST(BinAngle, ArithmeticWrapsModuloOneTurn) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<uint32_t> any;
    for (int i = 0; i < 100000; ++i) {
        const uint32_t a = any(rng), b = any(rng);
        const BinAngle x = BinAngle::from_counts(a), y = BinAngle::from_counts(b);
        ASSERT_EQ((x + y).counts(), static_cast<uint32_t>(uint64_t{a} + b));
        ASSERT_EQ((x - y).counts(), static_cast<uint32_t>(uint64_t{a} + (uint64_t{1} << 32) - b));
        ASSERT_EQ((-x).counts(), static_cast<uint32_t>((uint64_t{1} << 32) - a));
        BinAngle z = x;
        z += y;
        z -= y;
        ASSERT_EQ(z, x);
        // Signed view: the same angle in [-2^31, 2^31).
        const int64_t s = x.signed_counts();
        ASSERT_EQ(static_cast<uint32_t>(static_cast<uint64_t>(s)), a);
        ASSERT_EQ(s < 0, a >= (1u << 31));
    }
    EXPECT_EQ(BinAngle::from_counts(0x80000000u).signed_counts(), INT32_MIN);
    EXPECT_EQ(BinAngle::from_counts(0xFFFFFFFFu).signed_counts(), -1);
    EXPECT_EQ(BinAngle::from_counts(0x7FFFFFFFu).signed_counts(), INT32_MAX);
}

TEST(BinAngle, HostConversionAgreesWithFixedPoint) {
    std::mt19937 rng(8);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    for (int i = 0; i < 1000000; ++i) {
        const int32_t raw = any(rng);
        const uint32_t fixed = BinAngle::from_radians(Q16::from_raw(raw)).counts();
        const uint32_t host = BinAngle::from_radians_double(raw / 65536.0).counts();
        // The double path loses ~2^-52 * 10430 turns ~ 0.01 count to the turn fraction.
        ASSERT_LE(std::abs(static_cast<int32_t>(fixed - host)), 1) << raw;
    }
    EXPECT_EQ(BinAngle::from_radians_double(-std::acos(-1.0) / 2).counts(), 3u << 30);
    EXPECT_EQ(BinAngle::from_radians_double(7 * std::acos(-1.0)).counts(), 1u << 31);
}
