// Overflow and algebraic properties of every Q16 operation and every fixed-point function on
// random and extreme inputs: results saturate at the rails, never wrap, keep their sign and
// range, and keep the symmetries of the real functions. Built into host-asan too, where
// UBSan turns any signed overflow, bad shift or out-of-bounds table read into a failure.
// (Exact agreement of + - * / with exact arithmetic is in q16_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "firmware/math/angle.hpp"
#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::BinAngle;
using mht::Q16;

namespace {

constexpr int32_t kOne = Q16::kOneRaw;
constexpr int32_t kPiRaw = 205887;

const int32_t kExtremes[] = {INT32_MIN,
                             INT32_MIN + 1,
                             INT32_MIN + 2,
                             -(1 << 30),
                             -65537,
                             -65536,
                             -65535,
                             -2,
                             -1,
                             0,
                             1,
                             2,
                             65535,
                             65536,
                             65537,
                             1 << 30,
                             INT32_MAX - 2,
                             INT32_MAX - 1,
                             INT32_MAX};

// Raw values mixing the rails, small numbers, every magnitude and uniform noise.
class RawSource {
public:
    explicit RawSource(uint32_t seed) : rng_(seed) {}
    int32_t operator()() {
        switch (kind_(rng_)) {
            case 0:
                return kExtremes[pick_(rng_) % (sizeof kExtremes / sizeof kExtremes[0])];
            case 1:
                return small_(rng_);
            case 2: {
                const auto mag = static_cast<int64_t>(std::exp2(log2_(rng_)));
                const int64_t v = (pick_(rng_) & 1u) != 0u ? -mag : mag;
                return static_cast<int32_t>(v > INT32_MAX ? INT32_MAX : v);
            }
            default:
                return any_(rng_);
        }
    }

private:
    std::mt19937 rng_;
    std::uniform_int_distribution<int> kind_{0, 3};
    std::uniform_int_distribution<uint32_t> pick_;
    std::uniform_int_distribution<int32_t> small_{-4 * kOne, 4 * kOne};
    std::uniform_real_distribution<double> log2_{0.0, 31.0};
    std::uniform_int_distribution<int32_t> any_{INT32_MIN, INT32_MAX};
};

const int kSamples = mht_test::kSanitized ? 200000 : 2000000;

int64_t sign_of(int64_t v) { return (v > 0) - (v < 0); }
int64_t clamp_wide(int64_t v) {
    return v > INT32_MAX ? INT32_MAX : (v < INT32_MIN ? INT32_MIN : v);
}

}  // namespace

TEST(Q16Overflow, ArithmeticSaturatesAndNeverWraps) {
    RawSource source(11);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = source(), b = source();
        const Q16 qa = Q16::from_raw(a), qb = Q16::from_raw(b);
        const int64_t wa = a, wb = b;
        // + and -: the exact sum clamped; in particular never the opposite sign of the sum.
        ASSERT_EQ((qa + qb).raw(), clamp_wide(wa + wb)) << a << " + " << b;
        ASSERT_EQ((qa - qb).raw(), clamp_wide(wa - wb)) << a << " - " << b;
        // *: sign of the product unless it rounds to zero; magnitude never above the exact one
        // by more than rounding, and on the rail when the exact product is beyond it.
        const int64_t prod = (qa * qb).raw();
        const int64_t exact_sign = sign_of(wa) * sign_of(wb);
        ASSERT_TRUE(prod == 0 || sign_of(prod) == exact_sign) << a << " * " << b;
        const double exact_prod = static_cast<double>(a) * static_cast<double>(b) / 65536.0;
        if (exact_prod > 2147483648.0) {
            ASSERT_EQ(prod, INT32_MAX) << a << " * " << b;
        }
        if (exact_prod < -2147483649.0) {
            ASSERT_EQ(prod, INT32_MIN) << a << " * " << b;
        }
        // /: sign of the quotient; |a/b| <= |a| when |b| >= 1; x/0 is the rail of x's sign.
        const int64_t quot = (qa / qb).raw();
        if (b == 0) {
            ASSERT_EQ(quot, a == 0 ? 0 : (a < 0 ? INT32_MIN : INT32_MAX));
        } else {
            ASSERT_TRUE(quot == 0 || sign_of(quot) == exact_sign) << a << " / " << b;
            if (wb >= kOne || wb <= -kOne) {
                ASSERT_LE(std::llabs(quot), std::llabs(wa) + 1);
            }
        }
        // Compound assignment is the same operation.
        Q16 c = qa;
        c += qb;
        ASSERT_EQ(c, qa + qb);
        c = qa;
        c *= qb;
        ASSERT_EQ(c, qa * qb);
    }
}

TEST(Q16Overflow, NegationAndAbsSaturateAtTheRails) {
    EXPECT_EQ(-Q16::min(), Q16::max());
    EXPECT_EQ(mht::abs(Q16::min()), Q16::max());
    EXPECT_EQ(-Q16::max(), Q16::from_raw(INT32_MIN + 1));
    RawSource source(12);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = source();
        const Q16 q = Q16::from_raw(a);
        ASSERT_EQ((-q).raw(), clamp_wide(-int64_t{a}));
        ASSERT_GE(mht::abs(q).raw(), 0) << a;
        ASSERT_EQ(mht::abs(q).raw(), clamp_wide(std::llabs(int64_t{a})));
        if (a != INT32_MIN) {
            ASSERT_EQ(-(-q), q);
        }
    }
}

TEST(Q16Overflow, ConversionsSaturate) {
    EXPECT_EQ(Q16::from_int(INT32_MAX), Q16::max());
    EXPECT_EQ(Q16::from_int(INT32_MIN), Q16::min());
    EXPECT_EQ(Q16::from_int(32767).raw(), 32767 * kOne);
    EXPECT_EQ(Q16::from_int(32768), Q16::max());
    EXPECT_EQ(Q16::from_int(-32768), Q16::min());  // exactly representable
    EXPECT_EQ(Q16::from_double(HUGE_VAL), Q16::max());
    EXPECT_EQ(Q16::from_double(-HUGE_VAL), Q16::min());
    EXPECT_EQ(Q16::from_double(32767.99999), Q16::max());  // 2147483647.3 raw
}

TEST(FixedMathProperties, SinCosStayInRangeAndKeepTheirSymmetries) {
    RawSource source(13);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = source();
        const Q16 x = Q16::from_raw(a);
        const int32_t s = mht::sin(x).raw(), c = mht::cos(x).raw();
        ASSERT_LE(std::abs(s), kOne) << a;
        ASSERT_LE(std::abs(c), kOne) << a;
        // sin^2 + cos^2 = 1 within the two 1-LSB errors: |s^2 + c^2 - 1| <= ~4 LSB.
        const double norm = (double(s) * s + double(c) * c) / 65536.0 - 65536.0;
        ASSERT_LE(std::fabs(norm), 4.0) << a;
        if (a != INT32_MIN) {
            ASSERT_EQ(mht::sin(-x).raw(), -s) << a;  // odd
            ASSERT_EQ(mht::cos(-x).raw(), c) << a;   // even
        }
    }
}

TEST(FixedMathProperties, BinAngleFoldsAreExact) {
    std::mt19937 rng(14);
    std::uniform_int_distribution<uint32_t> any;
    const BinAngle half_turn = BinAngle::from_counts(1u << 31);
    const BinAngle quarter = BinAngle::from_counts(1u << 30);
    for (int i = 0; i < kSamples; ++i) {
        const BinAngle a = BinAngle::from_counts(any(rng));
        const int32_t s = mht::sin(a).raw();
        ASSERT_EQ(mht::sin(half_turn - a).raw(), s) << a.counts();   // sin(pi - a) = sin a
        ASSERT_EQ(mht::sin(a + half_turn).raw(), -s) << a.counts();  // sin(a + pi) = -sin a
        ASSERT_EQ(mht::sin(-a).raw(), -s) << a.counts();
        ASSERT_EQ(mht::cos(a).raw(), mht::sin(a + quarter).raw()) << a.counts();
        ASSERT_EQ(mht::cos(-a).raw(), mht::cos(a).raw()) << a.counts();
    }
}

TEST(FixedMathProperties, Atan2RangeOddnessAndScaleInvariance) {
    RawSource source(15);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t y = source(), x = source();
        const Q16 qy = Q16::from_raw(y), qx = Q16::from_raw(x);
        const int32_t t = mht::atan2(qy, qx).raw();
        ASSERT_GE(t, -kPiRaw);
        ASSERT_LE(t, kPiRaw);
        if (y != INT32_MIN && y != 0) {
            ASSERT_EQ(mht::atan2(-qy, qx).raw(), -t) << y << "," << x;
        }
        if (y == 0 && x == 0) {
            ASSERT_EQ(t, 0);
        }
        // Halving both legs (exact for even raws) changes the angle by at most 1 LSB of
        // rounding noise: the ratio, not the magnitude, matters.
        if (y % 2 == 0 && x % 2 == 0 && (y != 0 || x != 0)) {
            const int32_t half = mht::atan2(Q16::from_raw(y / 2), Q16::from_raw(x / 2)).raw();
            ASSERT_LE(std::abs(half - t), 1) << y << "," << x;
        }
    }
}

TEST(FixedMathProperties, Atan2InvertsSinCos) {
    std::mt19937 rng(16);
    std::uniform_int_distribution<int32_t> angle(-kPiRaw + 1, kPiRaw - 1);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = angle(rng);
        const Q16 x = Q16::from_raw(a);
        // Radius 1 only carries 16 bits per leg: atan2 of the rounded legs is within
        // 1/|v| ~ 1 LSB of the angle, plus the atan2 error.
        const int32_t back = mht::atan2(mht::sin(x), mht::cos(x)).raw();
        ASSERT_LE(std::abs(back - a), 3) << a;
    }
}

TEST(FixedMathProperties, SqrtIsMonotoneNonNegativeAndSquaresBack) {
    RawSource source(17);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = source();
        const int32_t r = mht::sqrt(Q16::from_raw(a)).raw();
        ASSERT_GE(r, 0) << a;
        if (a <= 0) {
            ASSERT_EQ(r, 0) << a;
            continue;
        }
        // r^2 (in raw units r^2 / 2^16) within half a step 2r/2^16 + 1 of a.
        const double back = double(r) * r / 65536.0;
        ASSERT_LE(std::fabs(back - a), double(r) / 65536.0 + 0.5) << a;
        if (a < INT32_MAX) {
            ASSERT_LE(r, mht::sqrt(Q16::from_raw(a + 1)).raw()) << a;
        }
    }
}

TEST(FixedMathProperties, AcosIsMonotoneInRangeAndReflects) {
    int32_t previous = INT32_MAX;
    for (int32_t a = -kOne - 4; a <= kOne + 4; ++a) {  // every input of the domain
        const int32_t r = mht::acos(Q16::from_raw(a)).raw();
        ASSERT_GE(r, 0);
        ASSERT_LE(r, kPiRaw);
        ASSERT_LE(r, previous) << "not non-increasing at " << a;
        previous = r;
        // acos(-x) = pi - acos(x), within the two roundings.
        ASSERT_LE(std::abs(mht::acos(Q16::from_raw(-a)).raw() - (kPiRaw - r)), 1) << a;
    }
    RawSource source(18);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t r = mht::acos(Q16::from_raw(source())).raw();
        ASSERT_GE(r, 0);
        ASSERT_LE(r, kPiRaw);
    }
}

TEST(FixedMathProperties, ReciprocalKeepsSignAndInvertsItself) {
    RawSource source(19);
    for (int i = 0; i < kSamples; ++i) {
        const int32_t a = source();
        const int32_t r = mht::reciprocal(Q16::from_raw(a)).raw();
        if (a == 0) {
            ASSERT_EQ(r, INT32_MAX);
            continue;
        }
        ASSERT_EQ(r < 0, a < 0) << a;  // never wraps into the other sign
        ASSERT_NE(r, 0) << a;          // |1/x| >= 2^32 / 2^31 = 2 raw
        // 1/(1/x) = x to within the rounding of 1/x, amplified by (1/x)' = x^2 ...
        if (std::llabs(int64_t{a}) >= kOne / 16 && std::llabs(int64_t{a}) <= 16 * kOne) {
            const int32_t back = mht::reciprocal(Q16::from_raw(r)).raw();
            const double tolerance = double(a) * double(a) / 4294967296.0 + 1.0;
            ASSERT_LE(std::fabs(double(back) - a), tolerance) << a;
        }
    }
}
