// Differential-drive kinematics (eqs. 1, 2, 9, 10): the firmware's Q16, float and double
// instances against the Eigen model (a 2x2 matrix and its numerical inverse).
// Tolerance: |a - b| <= 1e-3 |b| + 1e-4 for every output of 10^6 random quantised inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/control/diff_drive.hpp"
#include "firmware/math/q16.hpp"
#include "tests/firmware/reference/reference_models.hpp"

namespace {

using mht::Q16;

constexpr double kRelTol = 1e-3;
constexpr double kAbsTol = 1e-4;
constexpr int kSamples = 1000000;

double quantise(double v) { return Q16::from_double(v).to_double(); }

template <class T>
T to_t(double v) {
    return mht::num<T>(v);
}

template <class T>
double to_d(T v) {
    return mht::NumTraits<T>::to_double(v);
}

struct Deviation {
    double max_abs = 0.0;
    double max_ratio = 0.0;  // |a - b| / (rel |b| + abs): <= 1 passes
    long failures = 0;
    void add(double got, double want) {
        const double d = std::abs(got - want);
        const double ratio = d / (kRelTol * std::abs(want) + kAbsTol);
        max_abs = std::max(max_abs, d);
        max_ratio = std::max(max_ratio, ratio);
        if (ratio > 1.0) ++failures;
    }
};

// Geometry and rates drawn over the physical envelope and beyond it (fast wheels, small
// wheels), all quantised to Q16 first so every instance sees the same numbers.
struct Sample {
    double r_w, c, left, right, v, omega;
};

Sample draw(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> radius(0.05, 0.3), track(0.1, 0.6);
    std::uniform_real_distribution<double> wheel(-40.0, 40.0), speed(-3.0, 3.0), turn(-3.0, 3.0);
    Sample s{quantise(radius(rng)), quantise(track(rng)), quantise(wheel(rng)),
             quantise(wheel(rng)), quantise(speed(rng)), quantise(turn(rng))};
    // Equal wheel rates (pure translation) and opposite ones (turn on the spot) are the cases
    // where one output must be exactly zero.
    const int kind = static_cast<int>(rng() % 8);
    if (kind == 0) s.right = s.left;
    if (kind == 1) s.right = -s.left;
    if (kind == 2) s.omega = 0.0;
    if (kind == 3) s.v = 0.0;
    return s;
}

struct Report {
    Deviation v, omega, left, right;
};

template <class T>
Report compare_with_reference() {
    std::mt19937_64 rng(20160418);
    Report rep;
    for (int i = 0; i < kSamples; ++i) {
        const Sample s = draw(rng);
        const mht::DiffDriveParams<T> p{to_t<T>(s.r_w), to_t<T>(s.c)};

        const mht::BodyRates<T> body =
            mht::body_rates_from_wheels(p, mht::WheelRates<T>{to_t<T>(s.left), to_t<T>(s.right)});
        const Eigen::Vector2d body_ref =
            mht_ref::body_from_wheels(s.r_w, s.c, Eigen::Vector2d(s.left, s.right));
        rep.v.add(to_d(body.v), body_ref(0));
        rep.omega.add(to_d(body.omega), body_ref(1));

        const mht::WheelRates<T> wheels =
            mht::wheel_rates_from_body(p, mht::BodyRates<T>{to_t<T>(s.v), to_t<T>(s.omega)});
        const Eigen::Vector2d wheels_ref =
            mht_ref::wheels_from_body(s.r_w, s.c, Eigen::Vector2d(s.v, s.omega));
        rep.left.add(to_d(wheels.left), wheels_ref(0));
        rep.right.add(to_d(wheels.right), wheels_ref(1));
    }
    return rep;
}

void print(const char* type, const Report& r) {
    std::printf(
        "[%s] %d samples, max |dev|: v %.3g m/s, omega %.3g rad/s, omega_l %.3g, omega_r %.3g "
        "rad/s; worst dev/tolerance %.3g\n",
        type, kSamples, r.v.max_abs, r.omega.max_abs, r.left.max_abs, r.right.max_abs,
        std::max({r.v.max_ratio, r.omega.max_ratio, r.left.max_ratio, r.right.max_ratio}));
}

void expect_within_tolerance(const Report& r) {
    EXPECT_EQ(r.v.failures, 0) << "v worst ratio " << r.v.max_ratio;
    EXPECT_EQ(r.omega.failures, 0) << "omega worst ratio " << r.omega.max_ratio;
    EXPECT_EQ(r.left.failures, 0) << "omega_l worst ratio " << r.left.max_ratio;
    EXPECT_EQ(r.right.failures, 0) << "omega_r worst ratio " << r.right.max_ratio;
}

}  // namespace

TEST(DiffDriveReference, Q16MatchesEigenModel) {
    const Report r = compare_with_reference<Q16>();
    print("Q16", r);
    expect_within_tolerance(r);
    // Each output rounds at most three times; anything near the tolerance would be a bug.
    EXPECT_LT(std::max({r.v.max_abs, r.omega.max_abs}), 10.0 / 65536.0);
}

TEST(DiffDriveReference, FloatMatchesEigenModel) {
    const Report r = compare_with_reference<float>();
    print("float", r);
    expect_within_tolerance(r);
}

TEST(DiffDriveReference, DoubleMatchesEigenModelToRounding) {
    const Report r = compare_with_reference<double>();
    print("double", r);
    EXPECT_LT(std::max({r.v.max_abs, r.omega.max_abs, r.left.max_abs, r.right.max_abs}), 1e-10);
}

// Eqs. 9-10 are the exact inverse of eqs. 1-2: a round trip in double returns the input.
TEST(DiffDriveReference, InverseUndoesForwardInDouble) {
    std::mt19937_64 rng(7);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const Sample s = draw(rng);
        const mht::DiffDriveParams<double> p{s.r_w, s.c};
        const mht::WheelRates<double> back =
            mht::wheel_rates_from_body(p, mht::body_rates_from_wheels(p, {s.left, s.right}));
        worst = std::max({worst, std::abs(back.left - s.left), std::abs(back.right - s.right)});
    }
    EXPECT_LT(worst, 1e-11);
}
