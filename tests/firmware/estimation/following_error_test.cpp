// The following-error detector alone (firmware/estimation/following_error.hpp), Q16, on the
// table's defaults: what latches, when, and what never is judged.
#include <gtest/gtest.h>

#include "firmware/estimation/following_error.hpp"
#include "firmware/params/params.hpp"

namespace {

using mht::kJointCount;
using mht::Q16;

constexpr int kHip = 0, kWheel = 2;

struct Rig {
    mht::FollowingErrorDetector<Q16> d;
    mht::FollowingErrorParams<Q16> p = mht::default_params<Q16>().follow;
    uint32_t judge_us = mht::seconds_to_us(p.time);
    Q16 cmd[kJointCount]{}, volts[kJointCount]{}, rate[kJointCount]{};
    // Ticks until the detector names `joint` (ticks + 1 if it never does within `ticks`).
    int ticks_to_latch(int joint, int ticks) {
        for (int k = 1; k <= ticks; ++k)
            if (d.update(cmd, volts, rate, p, judge_us) == joint) return k;
        return ticks + 1;
    }
};

Q16 q(double v) { return Q16::from_double(v); }

TEST(FollowingError, AJammedHipCommandedSlowlyLatchesAfterFollowTime) {
    Rig r;
    r.cmd[kHip] = q(-0.04);  // the ramp's slow posture command
    r.volts[kHip] = q(-1.0);  // past the dead-band, towards it
    // follow.time = 0.15 s at 100 Hz; Q16 rounding of error / time may owe the last LSB a tick late.
    EXPECT_NEAR(r.ticks_to_latch(kHip, 100), 15, 1);
}

TEST(FollowingError, ACommandBelowTheOwedRateTakesLongerAndOneFarBelowIsStillSeen) {
    Rig r;
    r.cmd[kHip] = q(0.01);  // half of error / time: owed 3 mrad after 0.3 s
    r.volts[kHip] = q(0.6);
    EXPECT_NEAR(r.ticks_to_latch(kHip, 100), 30, 1);
}

TEST(FollowingError, AJointThatMovesATenthOfItsCommandFollows) {
    Rig r;
    r.cmd[kHip] = q(0.04);
    r.volts[kHip] = q(3.0);
    r.rate[kHip] = q(0.004);  // 0.3 mrad in 7.5 ticks: restarts before 3 mrad are owed
    EXPECT_EQ(r.ticks_to_latch(kHip, 300), 301);
}

TEST(FollowingError, AClosedValveOrAVoltageAgainstTheCommandIsNeverJudged) {
    Rig r;
    r.cmd[kHip] = q(0.3);
    r.volts[kHip] = q(0.4);  // inside follow.open_voltage_leg: no flow, only creep
    EXPECT_EQ(r.ticks_to_latch(kHip, 300), 301);
    r.volts[kHip] = q(-5.0);  // a reversal: the PID still pushes the old way
    EXPECT_EQ(r.ticks_to_latch(kHip, 300), 301);
    r.cmd[kWheel] = q(2.0);
    r.volts[kWheel] = q(0.7);  // inside follow.open_voltage_wheel
    EXPECT_EQ(r.ticks_to_latch(kWheel, 300), 301);
}

TEST(FollowingError, AStepUpInTheCommandIsNotOwedAtOnce) {
    Rig r;
    r.cmd[kWheel] = q(0.009);  // a wheel holding at its relief, standing
    r.volts[kWheel] = q(0.95);
    for (int k = 0; k < 14; ++k) ASSERT_LT(r.d.update(r.cmd, r.volts, r.rate, r.p, r.judge_us), 0);
    r.cmd[kWheel] = q(0.29);  // stepped up: owed at most 0.02 rad/s, not 0.29
    r.volts[kWheel] = q(1.7);
    EXPECT_LT(r.d.update(r.cmd, r.volts, r.rate, r.p, r.judge_us), 0);
}

TEST(FollowingError, TheLowestJointIsNamedAndResetForgets) {
    Rig r;
    for (int j : {4, 9}) {
        r.cmd[j] = q(0.5);
        r.volts[j] = q(6.0);
    }
    EXPECT_NEAR(r.ticks_to_latch(4, 100), 15, 1);
    r.d.reset();
    for (int k = 0; k < 14; ++k) ASSERT_LT(r.d.update(r.cmd, r.volts, r.rate, r.p, r.judge_us), 0);
}

}  // namespace
