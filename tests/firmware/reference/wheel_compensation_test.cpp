// Wheel compensation: spreading the wheels from the steering posture (separation 0.450 m) to
// the ramp posture (0.930 m) with the chassis held still, the contacts must not slide.
//
// The fixed-point posture law and wheel mix command the joints each tick; the joints follow
// exactly (ideal actuators) and the sliding speed of each wheel's material point at its ground
// contact is computed from the independent rigid-body model (tests/firmware/reference/leg_reference.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "firmware/control/posture_law.hpp"
#include "firmware/control/wheel_compensation.hpp"
#include "firmware/estimation/posture_estimate.hpp"
#include "tests/firmware/reference/leg_reference.hpp"

namespace {

using mht::Q16;
constexpr double kDt = 0.01;
const mht::ref::Geometry kRef{};

struct Joints {
    std::array<mht::ref::LegQ, 4> leg;
    std::array<double, 4> wheel{};
};

Joints posture_joints(double height, double separation) {
    const mht::LegGeometry<double> g;
    Joints j;
    for (int i = 0; i < 4; ++i) {
        const double hip_x = mht::ref::is_front(i) ? kRef.hip_x : -kRef.hip_x;
        const double x = (mht::ref::is_front(i) ? 0.5 : -0.5) * separation - hip_x;
        const mht::LegIkResult<double> ik =
            mht::leg_inverse(g, mht::LegPoint<double>{x, -(height - kRef.wheel_radius)});
        j.leg[i] = {ik.q.hip, ik.q.knee};
    }
    return j;
}

double separation_of(const Joints& j) {
    auto x = [&](int i) {
        return mht::ref::hip_position(kRef, i).x() + mht::ref::wheel_centre(kRef, j.leg[i].hip, j.leg[i].knee).x();
    };
    return (x(0) + x(1) - x(2) - x(3)) / 2;
}

struct SpreadResult {
    double max_slip = 0;         // m/s, over all wheels and ticks
    double final_separation = 0;
    double max_wheel_rate = 0;   // rad/s
    double reach_time = -1;      // s, first |separation - 0.93| <= 5 mm
};

// compensate = false commands the wheels to stand still: the negative control.
SpreadResult spread_wheels(bool compensate, double seconds) {
    const mht::ChassisGeometry<Q16> g;
    const mht::PostureLawParams<Q16> p;
    const mht::PostureSetpoint<Q16> target{Q16::zero(), Q16::zero(), Q16::from_double(0.409),
                                           Q16::from_double(0.930)};
    Joints j = posture_joints(0.409, 0.450);
    SpreadResult out;
    const int ticks = static_cast<int>(seconds / kDt);
    for (int n = 0; n < ticks; ++n) {
        mht::LegState<Q16> legs[4];
        for (int i = 0; i < 4; ++i) {
            legs[i] = mht::leg_state(g.leg, mht::LegAngles<Q16>{Q16::from_double(j.leg[i].hip),
                                                                Q16::from_double(j.leg[i].knee)});
        }
        const mht::PostureEstimate<Q16> est = mht::estimate_posture(g, Q16::zero(), Q16::zero(), legs);
        const mht::PostureCommand<Q16> cmd =
            mht::posture_law(g, p, target, est, legs, Q16::from_double(kDt));
        Q16 wheel_rate[4];
        mht::mix_wheel_rates(g.wheel_radius, cmd, Q16::zero(), Q16::zero(), wheel_rate);
        for (int i = 0; i < 4; ++i) {
            const double hip_rate = cmd.rates[i].hip.to_double();
            const double knee_rate = cmd.rates[i].knee.to_double();
            const double w_rate = compensate ? wheel_rate[i].to_double() : 0.0;
            // Instantaneous slip: the rigid-body model over a 1 us step at these rates.
            const double h = 1e-6;
            const mht::ref::LegQ q1{j.leg[i].hip + hip_rate * h, j.leg[i].knee + knee_rate * h};
            const double slip =
                mht::ref::contact_slip_speed(kRef, j.leg[i], j.wheel[i], q1, j.wheel[i] + w_rate * h, h);
            out.max_slip = std::max(out.max_slip, std::abs(slip));
            out.max_wheel_rate = std::max(out.max_wheel_rate, std::abs(w_rate));
            // The joints follow the command exactly over the tick.
            j.leg[i].hip += hip_rate * kDt;
            j.leg[i].knee += knee_rate * kDt;
            j.wheel[i] += w_rate * kDt;
        }
        if (out.reach_time < 0 && std::abs(separation_of(j) - 0.930) <= 0.005) out.reach_time = (n + 1) * kDt;
    }
    out.final_separation = separation_of(j);
    return out;
}

TEST(WheelCompensation, SpreadingTheWheelsWithTheChassisStillDoesNotSlide) {
    const SpreadResult r = spread_wheels(true, 8.0);
    std::printf("spread 0.450 -> 0.930 m: max contact sliding speed %.3g mm/s, max wheel rate "
                "%.3g rad/s, separation %.4f m reached (5 mm) after %.2f s\n",
                r.max_slip * 1e3, r.max_wheel_rate, r.final_separation, r.reach_time);
    EXPECT_LE(r.max_slip, 1e-3);
    EXPECT_NEAR(r.final_separation, 0.930, 0.002);
    EXPECT_GT(r.reach_time, 0.0);
    EXPECT_GT(r.max_wheel_rate, 0.5);  // the wheels really had to turn
}

TEST(WheelCompensation, WithoutCompensationTheSameMotionSlides) {
    // The negative control: wheels held still, the same leg motion drags the contacts.
    const SpreadResult r = spread_wheels(false, 2.0);
    std::printf("uncompensated: max contact sliding speed %.3g mm/s\n", r.max_slip * 1e3);
    EXPECT_GT(r.max_slip, 0.05);
}

TEST(WheelCompensation, DriveRatesAddOnTopPerSide) {
    mht::PostureCommand<double> cmd;
    for (int i = 0; i < 4; ++i) {
        cmd.rates[i] = {0.1 * (i + 1), -0.05 * (i + 1)};
        cmd.wheel_xdot[i] = 0.02 * (i + 1);
    }
    double still[4], driven[4];
    mht::mix_wheel_rates(0.1, cmd, 0.0, 0.0, still);
    mht::mix_wheel_rates(0.1, cmd, 2.0, -3.0, driven);
    for (int i = 0; i < 4; ++i) {
        // xdot / r_w + q_hip_dot + q_knee_dot (conventions.hpp)
        EXPECT_NEAR(still[i], cmd.wheel_xdot[i] / 0.1 + cmd.rates[i].hip + cmd.rates[i].knee, 1e-12);
        EXPECT_NEAR(driven[i] - still[i], mht::is_left(static_cast<mht::Leg>(i)) ? 2.0 : -3.0, 1e-12);
    }
}

}  // namespace
