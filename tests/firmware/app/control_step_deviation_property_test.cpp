// The overflow property test's long-sequence half (control_step_overflow_property_test.cpp
// checks limits and signs over 3-tick sequences): here the Q16 control step must stay within
// a stated bound of its double reference, |V_q16 - V_double|, over 60-tick sequences whose
// joint integrators wind up to the rail and are then released.
//
// Sequence (fresh ControlStep<Q16> and <double>, the same Q16 inputs, both controllers): FOLLOW
// requested at tick 0; a posture near the working region, the IMU near g, a leader held off
// the setpoint (a new camera frame every third tick, 30 Hz); every joint's measured rate held
// at a constant 0.1-0.6 rad/s (legs) or 1-4 rad/s (wheels) against the command, so the rate
// error persists and each PID integral winds up (the joint keeps moving, so neither the stuck
// nor the following-error check stops the step); at tick 30 the measured rates change sign and
// the integrals unwind through the linear range.
//
// The bound, from the arithmetic: both builds see identical inputs, so a voltage differs only
// through the desired joint rate r (Q16 trigonometry and rounding in the posture law, the
// follower and the mixer) and the PID's own rounding. With delta_r the Q16 error of r:
//   |dV| <= K_P delta_r + K_I delta_r t + ticks x 1 LSB
// delta_r: hip/knee 2e-3 rad/s (twice the posture law's Q16 trigonometry, ~1e-3, measured by
// posture_reference_test); wheel 1e-2 rad/s (the follower's speed and turn-rate tolerance,
// 1e-3 |v| + 1e-4 m/s and the same in rad/s from leader_follower_reference_test, over r_w =
// 0.1 m and times the half-track, doubled). With the default gains (hip/knee 10 V/(rad/s),
// 50 V/rad; wheel 2.5, 12) over t <= 0.6 s: 0.08 V legs, 0.1 V wheels; asserted as kBoundV.
// Compared where both builds are in the same active mode (a mode decision at a threshold is
// not an arithmetic error; such ticks are counted and must be rare).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "firmware/app/control_step.hpp"
#include "tests/target/pil/step_words.hpp"

namespace {

using namespace mht;

constexpr int kSequences = 3000;
constexpr int kTicks = 60;
constexpr int kFlipTick = 30;
constexpr double kBoundLegV = 0.08;
constexpr double kBoundWheelV = 0.10;

struct Gen {
    std::mt19937_64 rng;
    explicit Gen(uint64_t seed) : rng(seed) {}
    double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
    bool coin(double p = 0.5) { return uni(0.0, 1.0) < p; }
    Q16 q(double lo, double hi) { return Q16::from_double(uni(lo, hi)); }
};

StepInputs<Q16> draw(Gen& g) {
    StepInputs<Q16> in;
    in.joints.present = true;
    in.joints.age_us = 2000;
    for (int leg = 0; leg < kLegCount; ++leg) {
        in.joints.value.angle[3 * leg] = g.q(-0.6, 0.6);
        in.joints.value.angle[3 * leg + 1] = g.q(-2.4, -0.4);
        in.joints.value.angle[3 * leg + 2] = g.q(-3.1, 3.1);
        for (int k = 0; k < 3; ++k) {
            const double mag = k == 2 ? g.uni(1.0, 4.0) : g.uni(0.1, 0.6);
            in.joints.value.rate[3 * leg + k] = Q16::from_double(g.coin() ? mag : -mag);
            in.joints.value.valid[3 * leg + k] = true;
        }
    }
    in.imu.present = true;
    in.imu.age_us = 1000;
    const double tilt = g.uni(0.0, 0.2), dir = g.uni(-M_PI, M_PI);
    in.imu.value.accel[0] = Q16::from_double(9.81 * std::sin(tilt) * std::cos(dir));
    in.imu.value.accel[1] = Q16::from_double(9.81 * std::sin(tilt) * std::sin(dir));
    in.imu.value.accel[2] = Q16::from_double(9.81 * std::cos(tilt));
    for (int i = 0; i < 3; ++i) in.imu.value.gyro[i] = g.q(-0.3, 0.3);
    in.leader.present = true;
    in.leader.age_us = 50000;
    in.leader.value.range = g.q(0.5, 4.0);
    in.leader.value.bearing = g.q(-0.6, 0.6);
    in.leader.value.quality = 200;
    in.command.mode_request = ModeRequest::Follow;
    in.command.range_d = g.q(0.6, 2.0);
    in.command.bearing_d = g.q(-0.2, 0.2);
    in.command.posture = {g.q(-0.15, 0.15), g.q(-0.15, 0.15), g.q(0.3, 0.45), g.q(0.4, 0.8)};
    in.command.turn_override = g.coin(0.2);
    in.command.controller = g.coin() ? ControllerKind::Paper : ControllerKind::Enhanced;
    in.command_age_us = 20000;
    return in;
}

struct Tally {
    long compared = 0, enhanced_compared = 0, beyond = 0, mode_differs = 0;
    long wound_sequences = 0;   // some joint at the rail for >= 10 ticks before the flip
    long unwinding_samples = 0; // compared after the flip with 0.5 V < |V_ref| < rail - 0.5 V
    double worst_leg = 0, worst_wheel = 0;
};

TEST(ControlStepDeviationProperty, Q16StaysWithinTheRoundingBoundOverWoundUpSequences) {
    const ControlStep<Q16> proto_q(default_params<Q16>());
    const ControlStep<double> proto_d(default_params<double>());
    const double rail = default_params<double>().pid.max_voltage;
    static ControlStep<Q16> sq(default_params<Q16>());
    static ControlStep<double> sd(default_params<double>());
    Gen g(0xB0D0);
    Tally t;
    for (int n = 0; n < kSequences; ++n) {
        StepInputs<Q16> iq = draw(g);
        sq = proto_q;
        sd = proto_d;
        int at_rail[kJointCount] = {};
        bool wound = false;
        for (int k = 0; k < kTicks; ++k) {
            if (k == kFlipTick)
                for (Q16& r : iq.joints.value.rate) r = -r;
            StepInputs<double> id = pil::convert_inputs<double>(iq);
            id.command.controller = iq.command.controller;
            StepOutputs<Q16> oq;
            StepOutputs<double> od;
            sq.run(iq, oq);
            sd.run(id, od);
            iq.command.mode_request = ModeRequest::None;
            if (k % 3 == 2) ++iq.leader.value.sequence;
            if (!is_active(oq.status.mode) || !is_active(od.status.mode)) continue;
            if (oq.status.mode != od.status.mode) {
                ++t.mode_differs;
                continue;
            }
            for (int j = 0; j < kJointCount; ++j) {
                const double r = od.voltage[j], q = oq.voltage[j].to_double(), d = std::abs(q - r);
                const bool wheel = j % kJointsPerLeg == static_cast<int>(JointKind::Wheel);
                ++t.compared;
                if (iq.command.controller == ControllerKind::Enhanced) ++t.enhanced_compared;
                double& worst = wheel ? t.worst_wheel : t.worst_leg;
                worst = std::max(worst, d);
                if (d > (wheel ? kBoundWheelV : kBoundLegV) && ++t.beyond <= 5)
                    ADD_FAILURE() << "sequence " << n << " tick " << k << " joint " << j << ": Q16 " << q
                                  << " V vs double " << r << " V";
                at_rail[j] = std::abs(r) >= rail - 1e-9 ? at_rail[j] + 1 : 0;
                if (k < kFlipTick && at_rail[j] >= 10) wound = true;
                if (k > kFlipTick && std::abs(r) > 0.5 && std::abs(r) < rail - 0.5) ++t.unwinding_samples;
            }
        }
        t.wound_sequences += wound ? 1 : 0;
    }
    std::printf("%d sequences x %d ticks: %ld voltages compared (%ld enhanced), worst |dV| hip/knee "
                "%.4f V (bound %.2f), wheel %.4f V (bound %.2f), %ld beyond; %ld sequences wound up "
                "to the rail, %ld unwinding samples, %ld ticks in different active modes\n",
                kSequences, kTicks, t.compared, t.enhanced_compared, t.worst_leg, kBoundLegV, t.worst_wheel,
                kBoundWheelV, t.beyond, t.wound_sequences, t.unwinding_samples, t.mode_differs);
    EXPECT_EQ(t.beyond, 0);
    // Exercised, not vacuous: most sequences drive, wind up and unwind.
    EXPECT_GT(t.compared, static_cast<long>(kSequences) * kTicks * kJointCount / 2);
    EXPECT_GT(t.enhanced_compared, t.compared / 4);
    EXPECT_GT(t.wound_sequences, kSequences / 2);
    EXPECT_GT(t.unwinding_samples, static_cast<long>(kSequences) * kJointCount);
    EXPECT_LT(t.mode_differs, t.compared / kJointCount / 1000 + 1);
}

}  // namespace
