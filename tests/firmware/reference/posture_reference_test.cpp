// Posture estimate and posture law, fixed point (and float) against the independent Eigen/double
// model of tests/firmware/reference/leg_reference.hpp.
//
// The law is compared on identical inputs: the reference gets the firmware's own (Q16) estimate
// and joint angles converted to double, so the figure measures the law's arithmetic, not the
// estimate's. Deviation = max |q_dot_fw - q_dot_ref| / max |q_dot_ref| over the 8 rates.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "firmware/control/posture_law.hpp"
#include "firmware/estimation/posture_estimate.hpp"
#include "tests/firmware/reference/leg_reference.hpp"

namespace {

using mht::Q16;
constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.01;

double d(Q16 v) { return v.to_double(); }
double d(float v) { return v; }
double d(double v) { return v; }

template <class T>
struct Case {
    mht::LegState<T> legs[mht::kLegCount];
    std::array<mht::ref::LegQ, 4> q_ref;
    double pitch = 0, roll = 0;
};

template <class T>
Case<T> make_case(const std::array<mht::ref::LegQ, 4>& q, double pitch, double roll) {
    Case<T> c;
    const mht::LegGeometry<T> g;
    for (int i = 0; i < 4; ++i) {
        const mht::LegAngles<T> a{mht::num<T>(q[i].hip), mht::num<T>(q[i].knee)};
        c.legs[i] = mht::leg_state(g, a);
        c.q_ref[i] = {d(a.hip), d(a.knee)};  // exactly what the firmware sees
    }
    c.pitch = d(mht::num<T>(pitch));
    c.roll = d(mht::num<T>(roll));
    return c;
}

std::array<mht::ref::LegQ, 4> random_legs(std::mt19937& rng, double knee_lo, double knee_hi) {
    std::uniform_real_distribution<double> hip(-0.7, 0.7);
    std::uniform_real_distribution<double> knee(knee_lo, knee_hi);
    std::array<mht::ref::LegQ, 4> q;
    for (auto& l : q) l = {hip(rng), knee(rng)};
    return q;
}

const mht::ref::Geometry kRef{};

template <class T>
class PostureReference : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float>;
TYPED_TEST_SUITE(PostureReference, NumberTypes);

TYPED_TEST(PostureReference, EstimateMatchesRigidBodyModel) {
    using T = TypeParam;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> tilt(-15 * kDeg, 15 * kDeg);
    const mht::ChassisGeometry<T> g;
    double worst_height = 0, worst_x = 0;
    for (int n = 0; n < 2000; ++n) {
        const Case<T> c = make_case<T>(random_legs(rng, -2.6, -0.1), tilt(rng), tilt(rng));
        const mht::PostureEstimate<T> e =
            mht::estimate_posture(g, mht::num<T>(c.pitch), mht::num<T>(c.roll), c.legs);
        const mht::ref::Posture r = mht::ref::estimate(kRef, c.pitch, c.roll, c.q_ref);
        worst_height = std::max(worst_height, std::abs(d(e.height) - r.height));
        for (int i = 0; i < 4; ++i) worst_x = std::max(worst_x, std::abs(d(e.wheel_x[i]) - r.wheel_x[i]));
    }
    std::printf("estimate vs reference: height %.3g m, wheel x %.3g m\n", worst_height, worst_x);
    EXPECT_LT(worst_height, 1e-4);
    EXPECT_LT(worst_x, 1e-4);
}


// Random leg angles in a box of the joint space.
struct AngleBox {
    double hip_lo = -0.7, hip_hi = 0.7, knee_lo = -2.4, knee_hi = -0.4;
};

// Legs near a posture (height, separation), each wheel perturbed by up to `spread` m: the
// regime of normal operation, where the errors are small and no limit acts.
std::array<mht::ref::LegQ, 4> legs_near_posture(std::mt19937& rng, double height, double separation,
                                               double spread) {
    std::uniform_real_distribution<double> unit(-1, 1);
    const mht::LegGeometry<double> g;
    std::array<mht::ref::LegQ, 4> q;
    for (int i = 0; i < 4; ++i) {
        const double hip_x = mht::ref::is_front(i) ? kRef.hip_x : -kRef.hip_x;
        const double x = (mht::ref::is_front(i) ? 0.5 : -0.5) * separation - hip_x + spread * unit(rng);
        const double z = -(height - kRef.wheel_radius) + spread * unit(rng);
        const mht::LegIkResult<double> ik = mht::leg_inverse(g, mht::LegPoint<double>{x, z});
        q[i] = {ik.q.hip, ik.q.knee};
    }
    return q;
}

constexpr double kRelativeFloor = 0.1;  // rad/s
constexpr double kLsb = 1.0 / 65536.0;

struct Deviation {
    double worst = 0;      // relative, cases with max |q_dot| >= kRelativeFloor
    double worst_abs = 0;  // rad/s, all cases
    int compared = 0;
    int rate_limited = 0, range_limited = 0, damped = 0;
    int flag_mismatches = 0;  // a joint within rounding of a range limit can go either way
};

// Runs the law on random cases; make_legs and the error size select the regime.
template <class T, class MakeLegs>
Deviation compare_law(uint32_t seed, int cases, double error_scale, MakeLegs make_legs) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> tilt(-10 * kDeg, 10 * kDeg);
    std::uniform_real_distribution<double> unit(-1, 1);
    const mht::ChassisGeometry<T> g;
    const mht::PostureLawParams<T> p;
    // The reference takes the firmware's parameters as the firmware holds them (a limit
    // rounded by half an LSB moves a range-limited rate by 50 LSB at dt = 10 ms).
    mht::ref::LawParams rp;
    rp.k_pitch = d(p.k_pitch);
    rp.k_roll = d(p.k_roll);
    rp.k_height = d(p.k_height);
    rp.k_wheel_x = d(p.k_wheel_x);
    rp.hip_rate_max = d(p.hip_rate_max);
    rp.knee_rate_max = d(p.knee_rate_max);
    rp.singular_threshold = d(p.damping.singular_threshold);
    rp.damping_max = d(p.damping.damping_max);
    rp.hip_min = d(p.limits.hip_min);
    rp.hip_max = d(p.limits.hip_max);
    rp.knee_min = d(p.limits.knee_min);
    rp.knee_max = d(p.limits.knee_max);
    Deviation dev;
    for (int n = 0; n < cases; ++n) {
        const Case<T> c = make_case<T>(make_legs(rng), tilt(rng), tilt(rng));
        const mht::PostureEstimate<T> e =
            mht::estimate_posture(g, mht::num<T>(c.pitch), mht::num<T>(c.roll), c.legs);
        const double separation = ((d(e.wheel_x[0]) + d(e.wheel_x[1])) - (d(e.wheel_x[2]) + d(e.wheel_x[3]))) / 2;
        mht::PostureSetpoint<T> s;
        s.pitch = mht::num<T>(d(e.pitch) + error_scale * 0.05 * unit(rng));
        s.roll = mht::num<T>(d(e.roll) + error_scale * 0.05 * unit(rng));
        s.height = mht::num<T>(d(e.height) + error_scale * 0.05 * unit(rng));
        s.wheel_separation = mht::num<T>(separation + error_scale * 0.1 * unit(rng));
        const mht::PostureCommand<T> cmd = mht::posture_law(g, p, s, e, c.legs, mht::num<T>(kDt));

        mht::ref::Posture re;
        re.pitch = d(e.pitch);
        re.roll = d(e.roll);
        re.height = d(e.height);
        for (int i = 0; i < 4; ++i) re.wheel_x[i] = d(e.wheel_x[i]);
        const mht::ref::Setpoint rs{d(s.pitch), d(s.roll), d(s.height), d(s.wheel_separation)};
        const mht::ref::LawResult r = mht::ref::posture_law(kRef, rp, rs, re, c.q_ref, kDt);

        double scale = 0, diff = 0;
        for (int i = 0; i < 4; ++i) {
            scale = std::max({scale, std::abs(r.rates[i](0)), std::abs(r.rates[i](1))});
            diff = std::max({diff, std::abs(d(cmd.rates[i].hip) - r.rates[i](0)),
                             std::abs(d(cmd.rates[i].knee) - r.rates[i](1))});
        }
        dev.worst_abs = std::max(dev.worst_abs, diff);
        // Relative to rates of at least 0.1 rad/s (6500 LSB): below that 1e-3 would be a
        // fraction of an LSB, and the absolute figure is the meaningful one.
        if (scale < kRelativeFloor) continue;
        dev.worst = std::max(dev.worst, diff / scale);
        ++dev.compared;
        const bool fw_rate = (cmd.limit_flags & mht::kLimitJointRate) != 0;
        const bool fw_range = (cmd.limit_flags & mht::kLimitJointRange) != 0;
        const bool fw_damped = (cmd.limit_flags & mht::kLimitSingularity) != 0;
        EXPECT_EQ(fw_rate, r.rate_limited) << "case " << n;
        EXPECT_EQ(fw_damped, r.damped) << "case " << n;
        dev.flag_mismatches += fw_range != r.range_limited;
        dev.rate_limited += fw_rate;
        dev.range_limited += fw_range;
        dev.damped += fw_damped;
    }
    return dev;
}

auto in_box(const AngleBox& b) {
    return [b](std::mt19937& rng) {
        std::uniform_real_distribution<double> hip(b.hip_lo, b.hip_hi);
        std::uniform_real_distribution<double> knee(b.knee_lo, b.knee_hi);
        std::array<mht::ref::LegQ, 4> q;
        for (auto& l : q) l = {hip(rng), knee(rng)};
        return q;
    };
}

TYPED_TEST(PostureReference, LawWithinRateLimitsMatchesReference) {
    // Around the steering and ramp postures with small errors: no limit acts, plain J^-1.
    Deviation dev = compare_law<TypeParam>(11, 3000, 0.6, [](std::mt19937& rng) {
        return legs_near_posture(rng, 0.409, rng() % 2 ? 0.45 : 0.93, 0.03);
    });
    std::printf("law, unlimited: %d cases >= 0.1 rad/s, max relative deviation %.3g; all 3000: "
                "max |deviation| %.3g rad/s (%.1f LSB) (rate-limited %d)\n",
                dev.compared, dev.worst, dev.worst_abs, dev.worst_abs / kLsb, dev.rate_limited);
    EXPECT_GT(dev.compared, 1000);
    EXPECT_LT(dev.rate_limited, 300);  // the regime is the unlimited one
    EXPECT_LE(dev.worst, 1e-3);
    EXPECT_LE(dev.worst_abs, 8 * kLsb);
}

TYPED_TEST(PostureReference, LawWithRateLimitingMatchesReference) {
    const Deviation dev = compare_law<TypeParam>(12, 3000, 3.0, in_box(AngleBox{}));
    std::printf("law, large errors: %d cases, max relative deviation %.3g (rate-limited %d)\n",
                dev.compared, dev.worst, dev.rate_limited);
    EXPECT_GT(dev.compared, 2500);
    EXPECT_GT(dev.rate_limited, 2000);  // the regime is exercised
    EXPECT_LE(dev.worst, 1e-3);
}

TYPED_TEST(PostureReference, LawNearTheStretchedLegMatchesReference) {
    const Deviation dev = compare_law<TypeParam>(13, 3000, 1.0, in_box(AngleBox{-0.7, 0.7, -0.19, -0.0005}));
    std::printf("law, damped: %d cases, max relative deviation %.3g (damped %d)\n", dev.compared,
                dev.worst, dev.damped);
    EXPECT_GT(dev.compared, 2500);
    EXPECT_GT(dev.damped, 2500);
    EXPECT_LE(dev.worst, 1e-3);
}

TYPED_TEST(PostureReference, LawAtJointRangeLimitsMatchesReference) {
    // Hips just inside +100 deg; knees just inside -170 deg (and so damped: sin 170 < s0).
    const Deviation hips = compare_law<TypeParam>(14, 2000, 1.0, in_box(AngleBox{1.735, 1.7450, -2.0, -0.5}));
    const Deviation knees = compare_law<TypeParam>(15, 2000, 1.0, in_box(AngleBox{-0.7, 0.7, -2.967, -2.96}));
    std::printf("law, at joint limits: max relative deviation %.3g, %.3g (range-limited %d, %d; "
                "flag disagreements at the rounding edge %d, %d)\n",
                hips.worst, knees.worst, hips.range_limited, knees.range_limited,
                hips.flag_mismatches, knees.flag_mismatches);
    EXPECT_GT(hips.compared, 1500);
    EXPECT_GT(knees.compared, 1500);
    EXPECT_GT(hips.range_limited, 500);
    EXPECT_GT(knees.range_limited, 500);
    EXPECT_LE(hips.flag_mismatches, hips.compared / 100);
    EXPECT_LE(knees.flag_mismatches, knees.compared / 100);
    EXPECT_LE(hips.worst, 1e-3);
    EXPECT_LE(knees.worst, 1e-3);
}

TEST(PostureLaw, FullyStretchedLegGivesBoundedRates) {
    // A stretched leg (q_k = 0) asked to extend further: undamped, J^-1 would be infinite.
    const mht::ChassisGeometry<Q16> g;
    mht::PostureLawParams<Q16> p;
    p.hip_rate_max = Q16::from_double(100.0);  // no rate limit: see the damped solve itself
    p.knee_rate_max = Q16::from_double(100.0);
    mht::LegState<Q16> legs[4];
    for (auto& l : legs) l = mht::leg_state(g.leg, mht::LegAngles<Q16>{Q16::zero(), Q16::zero()});
    const mht::PostureEstimate<Q16> e = mht::estimate_posture(g, Q16::zero(), Q16::zero(), legs);
    mht::PostureSetpoint<Q16> s{Q16::zero(), Q16::zero(), Q16::from_double(0.9),
                                Q16::from_double(0.6)};
    const mht::PostureCommand<Q16> cmd = mht::posture_law(g, p, s, e, legs, Q16::from_double(kDt));
    EXPECT_NE(cmd.limit_flags & mht::kLimitSingularity, 0u);
    // Bound: |qdot| <= |v_n| / (2 lambda) with v_n = |v| / L1; here |v| <= 2 * 0.25 + 1 * 0.3.
    const double bound = (0.8 / 0.28) / (2 * 0.1);
    for (const auto& r : cmd.rates) {
        EXPECT_LE(std::abs(r.hip.to_double()), bound);
        EXPECT_LE(std::abs(r.knee.to_double()), bound);
    }
}

}  // namespace
