// Accuracy of the fixed-point atan2 against double: <= 2 LSB from the exactly-rounded result.
//
// The domain has 2^64 points, so it is sampled (2.9e7 points in all):
//   - every pair of a set of edge values (rails, INT32_MIN, 0, +-1 LSB, +-1, +-1 +- 1 LSB, ...),
//   - every pair in [-2048, 2048]^2 (1.68e7: every small-integer direction, the axes, the
//     diagonals, atan2(0, 0)),
//   - 4e6 uniform random raw pairs,
//   - 4e6 pairs with log-uniform magnitudes and random signs (huge and tiny ratios),
//   - 4e6 pairs near the diagonals and the axes (where the octant fold switches).
// The reference is std::atan2 on the raw integers (the common 2^-16 scale cancels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <random>

#include "firmware/math/fixed_math.hpp"
#include "tests/firmware/math/fixed_math_error_stats.hpp"

using mht::Q16;
using mht_test::ErrorStats;

namespace {

constexpr double kRawPerUnit = 65536.0;
constexpr int32_t kPiRaw = 205887;  // round(pi * 2^16)

const int32_t kEdges[] = {INT32_MIN,  INT32_MIN + 1, -1073741824, -65537, -65536, -65535,
                          -205887,    -102944,       -2,          -1,     0,      1,
                          2,          102944,        205887,      65535,  65536,  65537,
                          1073741824, INT32_MAX - 1, INT32_MAX,   3,      -3,     46341};

class Atan2Check {
public:
    void operator()(int32_t y, int32_t x) {
        const int32_t got = mht::atan2(Q16::from_raw(y), Q16::from_raw(x)).raw();
        const double exact = std::atan2(static_cast<double>(y), static_cast<double>(x));
        stats.add(got, exact * kRawPerUnit, y, x);
        if (got < -kPiRaw || got > kPiRaw) ++out_of_range;
    }
    ErrorStats stats;
    int out_of_range = 0;
};

int scaled(int n) { return mht_test::kSanitized ? n / 64 : n; }

void expect_within_contract(const Atan2Check& check, const char* what) {
    check.stats.report(what);
    EXPECT_LE(check.stats.max_rounded, 2)
        << "at y=" << check.stats.worst_rounded.a << " x=" << check.stats.worst_rounded.b;
    EXPECT_EQ(check.out_of_range, 0) << "result outside [-pi, pi]";
}

}  // namespace

TEST(Atan2Accuracy, EveryPairOfEdgeValues) {
    Atan2Check check;
    for (int32_t y : kEdges)
        for (int32_t x : kEdges) check(y, x);
    expect_within_contract(check, "atan2 edge pairs");
}

TEST(Atan2Accuracy, EverySmallIntegerPair) {
    Atan2Check check;
    const int32_t limit = mht_test::kSanitized ? 256 : 2048;
    for (int32_t y = -limit; y <= limit; ++y)
        for (int32_t x = -limit; x <= limit; ++x) check(y, x);
    expect_within_contract(check, "atan2 all pairs in [-2048,2048]^2");
}

TEST(Atan2Accuracy, UniformRandomPairs) {
    std::mt19937 rng(1);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    Atan2Check check;
    for (int i = 0; i < scaled(4000000); ++i) check(any(rng), any(rng));
    expect_within_contract(check, "atan2 uniform random");
}

TEST(Atan2Accuracy, LogUniformMagnitudesHugeAndTinyRatios) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> log2_magnitude(0.0, 31.0);
    std::bernoulli_distribution negative(0.5);
    auto draw = [&] {
        const auto mag = static_cast<int64_t>(std::exp2(log2_magnitude(rng)));
        const int64_t v = negative(rng) ? -mag : mag;
        return static_cast<int32_t>(v > INT32_MAX ? INT32_MAX : v);
    };
    Atan2Check check;
    for (int i = 0; i < scaled(4000000); ++i) check(draw(), draw());
    expect_within_contract(check, "atan2 log-uniform magnitudes");
}

TEST(Atan2Accuracy, NearDiagonalsAndAxes) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int32_t> any(INT32_MIN / 2, INT32_MAX / 2);
    std::uniform_int_distribution<int32_t> offset(-1000, 1000);
    Atan2Check check;
    for (int i = 0; i < scaled(1000000); ++i) {
        const int32_t v = any(rng);
        const int32_t d = offset(rng);
        check(v, v + d);   // first/third-quadrant diagonal
        check(v, -v + d);  // second/fourth-quadrant diagonal
        check(d, v);       // near the x axis
        check(v, d);       // near the y axis
    }
    expect_within_contract(check, "atan2 near diagonals and axes");
}

// On the axes and diagonals the result is the exactly-rounded one (0 LSB), not just <= 2.
TEST(Atan2Accuracy, AxesAndDiagonalsAreExactlyRounded) {
    const int32_t values[] = {1, 65536, 3 << 20, INT32_MAX};
    auto rounded = [](double radians) { return std::lround(radians * kRawPerUnit); };
    const double pi = std::acos(-1.0);
    EXPECT_EQ(mht::atan2(Q16::zero(), Q16::zero()).raw(), 0);
    EXPECT_EQ(mht::atan2(Q16::zero(), Q16::from_raw(-1)).raw(), kPiRaw);  // +pi: atan2(+0, -x)
    EXPECT_EQ(mht::atan2(Q16::min(), Q16::min()).raw(), rounded(-0.75 * pi));
    for (int32_t v : values) {
        const Q16 p = Q16::from_raw(v), n = Q16::from_raw(-v), z = Q16::zero();
        EXPECT_EQ(mht::atan2(z, p).raw(), 0) << v;
        EXPECT_EQ(mht::atan2(z, n).raw(), rounded(pi)) << v;
        EXPECT_EQ(mht::atan2(p, z).raw(), rounded(0.5 * pi)) << v;
        EXPECT_EQ(mht::atan2(n, z).raw(), -rounded(0.5 * pi)) << v;
        EXPECT_EQ(mht::atan2(p, p).raw(), rounded(0.25 * pi)) << v;
        EXPECT_EQ(mht::atan2(p, n).raw(), rounded(0.75 * pi)) << v;
        EXPECT_EQ(mht::atan2(n, n).raw(), -rounded(0.75 * pi)) << v;
        EXPECT_EQ(mht::atan2(n, p).raw(), -rounded(0.25 * pi)) << v;
    }
}

// atan2_angle: the same angle before the Q16 rounding, as a binary angle. Its requirement
// (fixed_math.hpp): the atan polynomial's own error, 1.66e-6 rad (0.11 LSB), plus the Q30
// arithmetic's truncations (ratio, six Horner steps, the fold: under ten of 2^-30 rad, 1e-8) and
// the binary angle's 1.5e-9 rad, over uniform random pairs and the edge values, instead of the Q16
// result's 0.5 LSB more (a sum of such angles fed to sincos then rounds once).
TEST(Atan2Angle, WithinThePolynomialsErrorOfTheExactAngle) {
    std::mt19937 rng(41);
    std::uniform_int_distribution<int32_t> any(INT32_MIN, INT32_MAX);
    double worst = 0.0;
    auto check = [&](int32_t y, int32_t x) {
        if (y == 0 && x == 0) return;
        const double got = mht::atan2_angle(Q16::from_raw(y), Q16::from_raw(x)).to_radians_double();
        double err = std::abs(got - std::atan2(static_cast<double>(y), static_cast<double>(x)));
        err = std::min(err, std::abs(err - 2.0 * M_PI));  // -pi and pi are one binary angle
        worst = std::max(worst, err);
    };
    for (int32_t y : kEdges)
        for (int32_t x : kEdges) check(y, x);
    for (int i = 0; i < 1000000; ++i) check(any(rng), any(rng));
    std::printf("atan2_angle: worst %.3g rad (%.4f LSB)\n", worst, worst * kRawPerUnit);
    EXPECT_LT(worst, 1.66e-6 + 1e-8 + 1.5e-9);
}
