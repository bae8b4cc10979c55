// The control step end to end on a kinematic joint plant, FOLLOW and LEADER_LOST: the
// leader-follower acts once per frame and holds between frames, integrates over the
// capture-to-capture interval, ignores frames older than the timeout, and LEADER_LOST ramps
// to a stop while the posture stays controlled.
#include "firmware/app/control_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using mht::FaultFamily;
using mht::Mode;
using mht::ModeRequest;
using mht::Q16;
using mht::test::dbl;
using mht::test::all_zero;
using mht::test::Rig;

template <class T>
class ControlStepFollow : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, float, double>;
TYPED_TEST_SUITE(ControlStepFollow, NumberTypes);

template <class T>
void run_ticks(Rig<T>& rig, int n) {
    for (int i = 0; i < n; ++i) rig.tick();
}

TYPED_TEST(ControlStepFollow, FollowActsOncePerFrameAndHoldsBetweenFrames) {
    Rig<TypeParam> rig;
    rig.leader_present = true;
    rig.leader_range = 1.3;  // 0.3 m too far: drive forward (below the speed limit)
    rig.leader_sequence = 1;
    rig.tick(ModeRequest::Follow);
    ASSERT_EQ(rig.out.status.mode, Mode::Follow);
    const double v1 = dbl(rig.out.telemetry.v_cmd);
    EXPECT_GT(v1, 0.0);
    EXPECT_LT(v1, 0.4);
    EXPECT_NEAR(dbl(rig.out.telemetry.e_x), 0.3, 1e-3);
    // Same frame, different numbers: not acted on (the law sees each frame once).
    rig.leader_range = 1.5;
    for (int i = 0; i < 10; ++i) {
        rig.tick();
        EXPECT_EQ(dbl(rig.out.telemetry.v_cmd), v1) << i;
        EXPECT_NEAR(dbl(rig.out.telemetry.e_x), 0.3, 1e-3);
    }
    // A new frame is.
    rig.leader_sequence = 2;
    rig.tick();
    EXPECT_NEAR(dbl(rig.out.telemetry.e_x), 0.5, 1e-3);
    EXPECT_GT(dbl(rig.out.telemetry.v_cmd), v1);
    // Wheels turn forward on both sides: positive wheel-rate commands.
    for (int i = 0; i < 4; ++i) EXPECT_GT(dbl(rig.out.telemetry.joint_rate_cmd[3 * i + 2]), 0.0);
}

TYPED_TEST(ControlStepFollow, TheLawIntegratesOverTheCaptureToCaptureInterval) {
    using T = TypeParam;
    for (const uint32_t second_age_us : {40000u, 60000u}) {
        Rig<T> rig;
        mht::Params<T> p = rig.step.params();
        p.lf.kp_x = p.lf.kd_x = mht::zero<T>();  // v_xd = K_Ix Int(e_x dt) alone
        p.lf.ki_x = mht::num<T>(1.0);
        p.lf.dead_zone_x = mht::zero<T>();
        ASSERT_TRUE(rig.step.set_params(p).ok());
        rig.leader_present = true;
        rig.leader_range = 1.5;  // e_x = 0.5 m
        rig.leader_sequence = 1;
        rig.tick(ModeRequest::Follow);  // first frame after the reset: dt = one period
        EXPECT_NEAR(dbl(rig.out.telemetry.v_cmd), 0.5 * 0.01, 2e-4);
        rig.tick();
        rig.tick();
        // Three periods later, a frame captured `second_age_us` ago (the first was 40 ms old):
        // capture-to-capture 30 ms, or 10 ms if this frame is 20 ms older.
        rig.leader_sequence = 2;
        rig.leader_age_us = second_age_us;
        rig.tick();
        const double dt = 0.03 - (second_age_us - 40000u) * 1e-6;
        EXPECT_NEAR(dbl(rig.out.telemetry.v_cmd), 0.5 * (0.01 + dt), 2e-4) << second_age_us;
    }
}

TYPED_TEST(ControlStepFollow, AFrameOlderThanTheTimeoutIsNotActedOn) {
    Rig<TypeParam> rig;
    rig.leader_present = true;
    rig.leader_range = 2.0;
    rig.leader_sequence = 1;
    rig.leader_age_us = 350000;
    rig.tick(ModeRequest::Follow);
    EXPECT_EQ(rig.out.status.mode, Mode::LeaderLost);
    EXPECT_EQ(dbl(rig.out.telemetry.v_cmd), 0.0);
    rig.leader_quality = 0;  // unusable frames do not count either
    rig.leader_age_us = 1000;
    rig.leader_sequence = 2;
    rig.tick();
    EXPECT_EQ(rig.out.status.mode, Mode::LeaderLost);
}

TYPED_TEST(ControlStepFollow, LeaderLostRampsToAStopAndResumesOnAFreshFrame) {
    Rig<TypeParam> rig;
    rig.leader_range = 3.0;
    rig.leader_bearing = 0.3;  // ahead-left: drive and turn
    rig.tick_with_frames();
    rig.tick(ModeRequest::Follow);
    for (int i = 0; i < 100; ++i) rig.tick_with_frames();
    ASSERT_EQ(rig.out.status.mode, Mode::Follow);
    const double v0 = dbl(rig.out.telemetry.v_cmd);
    const double w0 = dbl(rig.out.telemetry.omega_cmd);
    ASSERT_GT(v0, 0.1);
    ASSERT_GT(w0, 0.05);

    // The camera stops sending; the last frame ages.
    int lost_tick = -1;
    double v_prev = v0, w_prev = w0;
    bool saw_ramp_flag = false;
    const auto& p = rig.step.params();
    const double dv = dbl(p.stop.max_accel) * 0.01, dw = dbl(p.stop.max_turn_accel) * 0.01;
    for (int i = 0; i < 200; ++i) {
        rig.leader_age_us += 10000;
        const auto& out = rig.tick();
        if (out.status.mode == Mode::LeaderLost && lost_tick < 0) lost_tick = i;
        if (lost_tick >= 0) {
            EXPECT_EQ(out.status.mode, Mode::LeaderLost);
            const double v = dbl(out.telemetry.v_cmd), w = dbl(out.telemetry.omega_cmd);
            EXPECT_LE(std::abs(v - v_prev), dv + 1e-4) << i;  // within the acceleration limit
            EXPECT_LE(std::abs(w - w_prev), dw + 1e-4) << i;
            EXPECT_GE(v, 0.0);
            if (v != 0.0) saw_ramp_flag |= (out.status.limit_flags & mht::kLimitAcceleration) != 0;
            v_prev = v;
            w_prev = w;
        } else {
            EXPECT_EQ(dbl(out.telemetry.v_cmd), v0);  // held while the frame is young enough
        }
    }
    // Entered after ~0.3 s without a usable frame (the last one was ~40 ms old already).
    ASSERT_GE(lost_tick, 0);
    EXPECT_NEAR(lost_tick * 0.01, 0.3 - 0.04, 0.03);
    EXPECT_EQ(v_prev, 0.0);
    EXPECT_EQ(w_prev, 0.0);
    EXPECT_EQ(dbl(rig.out.telemetry.v_cmd), 0.0);
    EXPECT_TRUE(saw_ramp_flag);
    EXPECT_EQ(rig.out.status.limit_flags & mht::kLimitAcceleration, 0u);  // stopped: no longer

    // A fresh frame: FOLLOW again, the law restarted.
    rig.leader_age_us = 40000;
    ++rig.leader_sequence;
    const auto& back = rig.tick();
    EXPECT_EQ(back.status.mode, Mode::Follow);
    EXPECT_GT(dbl(back.telemetry.v_cmd), 0.0);
}

TYPED_TEST(ControlStepFollow, LeaderLostKeepsControllingThePosture) {
    Rig<TypeParam> rig;
    rig.leader_present = false;
    rig.command_posture(0.409, 0.450);
    rig.tick(ModeRequest::Follow);  // no leader at all: straight to LEADER_LOST
    ASSERT_EQ(rig.out.status.mode, Mode::LeaderLost);
    run_ticks(rig, 700);
    EXPECT_EQ(rig.out.status.mode, Mode::LeaderLost);
    EXPECT_NEAR(rig.height(), 0.409, 0.005);
    EXPECT_NEAR(rig.separation(), 0.450, 0.005);
}

}  // namespace
