// Q16 arithmetic: rounding, saturation at the rails, explicit-only conversions.
#include "firmware/math/q16.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>

using mht::Q16;

static_assert(!std::is_convertible_v<double, Q16>, "Q16 x = 0.5; must not compile");
static_assert(!std::is_convertible_v<int, Q16>, "Q16 x = 1; must not compile");
static_assert(!std::is_constructible_v<Q16, double>, "no constructor from double at all");
static_assert((Q16::one() / Q16::from_int(3)).raw() == 21845, "division folds at compile time");
static_assert((Q16::from_int(-1) / Q16::from_int(2)).raw() == -32768, "exact halves");

namespace {

// The exact result of a rational raw operation, saturated like Q16 does.
int32_t saturate(long double v) {
    if (v >= 2147483647.0L) return INT32_MAX;
    if (v <= -2147483648.0L) return INT32_MIN;
    return static_cast<int32_t>(v);
}

int32_t nearest(long double exact) {
    // Ties half away from zero, as Q16 division does (multiplication ties toward +inf).
    return saturate(exact < 0 ? -std::floor(-exact + 0.5L) : std::floor(exact + 0.5L));
}

}  // namespace

TEST(Q16, ConversionsRoundToNearest) {
    EXPECT_EQ(Q16::from_double(1.0).raw(), 65536);
    EXPECT_EQ(Q16::from_double(-0.5).raw(), -32768);
    EXPECT_EQ(Q16::from_double(0.4 / 65536.0).raw(), 0);
    EXPECT_EQ(Q16::from_double(0.6 / 65536.0).raw(), 1);
    EXPECT_EQ(Q16::from_double(-0.6 / 65536.0).raw(), -1);
    EXPECT_EQ(Q16::from_double(1e12), Q16::max());
    EXPECT_EQ(Q16::from_double(-1e12), Q16::min());
    EXPECT_EQ(Q16::from_double(std::nan("")), Q16::zero());
    EXPECT_EQ(Q16::from_int(40000), Q16::max());
    EXPECT_EQ(Q16::from_int(-3).raw(), -3 * 65536);
    EXPECT_DOUBLE_EQ(Q16::from_raw(98304).to_double(), 1.5);
}

TEST(Q16, AddSubSaturateNeverWrap) {
    EXPECT_EQ(Q16::max() + Q16::one(), Q16::max());
    EXPECT_EQ(Q16::min() - Q16::one(), Q16::min());
    EXPECT_EQ(-Q16::min(), Q16::max());
    EXPECT_EQ(Q16::min() + Q16::max(), Q16::from_raw(-1));
    EXPECT_EQ(mht::abs(Q16::min()), Q16::max());
}

TEST(Q16, RandomAndExtremeOperandsMatchExactArithmetic) {
    std::mt19937 rng(12345);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    std::uniform_int_distribution<int32_t> small(-(1 << 20), 1 << 20);
    const int32_t extremes[] = {INT32_MIN, INT32_MIN + 1, -65536,        -1,       0,
                                1,         65536,         INT32_MAX - 1, INT32_MAX};
    auto check = [](int32_t a, int32_t b) {
        const Q16 qa = Q16::from_raw(a), qb = Q16::from_raw(b);
        const long double la = a, lb = b;
        ASSERT_EQ((qa + qb).raw(), saturate(la + lb)) << a << " + " << b;
        ASSERT_EQ((qa - qb).raw(), saturate(la - lb)) << a << " - " << b;
        const long double prod = la * lb / 65536.0L;
        ASSERT_EQ((qa * qb).raw(), saturate(std::floor(prod + 0.5L))) << a << " * " << b;
        if (b != 0) {
            ASSERT_EQ((qa / qb).raw(), nearest(la * 65536.0L / lb)) << a << " / " << b;
        } else {
            ASSERT_EQ((qa / qb).raw(), a == 0 ? 0 : (a < 0 ? INT32_MIN : INT32_MAX));
        }
    };
    for (int32_t a : extremes)
        for (int32_t b : extremes) check(a, b);
    for (int i = 0; i < 2000000; ++i) {
        check(any(rng), any(rng));
        check(small(rng), small(rng));
        check(any(rng), small(rng));
    }
}

// Division is where fast algorithms go wrong: exact halves (ties), remainders of 0 and d - 1,
// divisors near powers of two and on both sides of 2^16 (where the estimate changes scale).
// Reference: round(n 2^16 / d) with a 64-bit integer division on the host.
TEST(Q16, DivisionExactOnTiesRemaindersAndPowersOfTwo) {
    std::mt19937 rng(777);
    std::uniform_int_distribution<int> log2_d(0, 31);
    std::uniform_int_distribution<uint32_t> any;
    auto expected = [](int64_t a, int64_t b) {
        const bool negative = (a < 0) != (b < 0);
        const uint64_t n = static_cast<uint64_t>(a < 0 ? -a : a);
        const uint64_t d = static_cast<uint64_t>(b < 0 ? -b : b);
        const uint64_t q = ((n << 17) + d) / (2 * d);  // floor(n 2^16 / d + 1/2)
        const int64_t v = negative ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
        return static_cast<int32_t>(v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : v));
    };
    int checked = 0;
    for (int i = 0; i < 1000000; ++i) {
        const int e = log2_d(rng);
        const uint32_t base = e == 31 ? 0x80000000u : (1u << e);
        // d around a power of two, or anywhere below the next one.
        uint32_t d = (any(rng) & 3u) == 0u ? base + (any(rng) % 5u) - 2u : base + any(rng) % base;
        if (d == 0u || d > 0x80000000u) d = base;
        // n: a multiple of d plus a remainder making the fraction a tie, 0, tiny or d - 1.
        const uint64_t whole = any(rng) % ((0x80000000u / d) + 1u);
        const uint64_t fractions[] = {0, 1, d / 2, (d + 1) / 2, d - 1, any(rng) % d};
        for (uint64_t r : fractions) {
            const uint64_t n = whole * d + r;
            if (n > 0x80000000u) continue;
            for (int sign = 0; sign < 4; ++sign) {
                const int64_t a = (sign & 1) ? -static_cast<int64_t>(n) : static_cast<int64_t>(n);
                const int64_t b = (sign & 2) ? -static_cast<int64_t>(d) : static_cast<int64_t>(d);
                if (a > INT32_MAX || b > INT32_MAX) continue;  // +2^31 is not a Q16
                const Q16 qa = Q16::from_raw(static_cast<int32_t>(a));
                const Q16 qb = Q16::from_raw(static_cast<int32_t>(b));
                ASSERT_EQ((qa / qb).raw(), expected(a, b)) << a << " / " << b;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 10000000);
}
