// Fault detection in the control step (fault_monitor.hpp), timed from the instant of the
// fault: stuck joint, encoder dropout, IMU dropout and implausible IMU samples each latch
// FAULT within 200 ms with a code naming the joint or sensor, all voltages are 0 from then
// on and only a reset leaves FAULT. And the other side: healthy motion (reversals, big
// reconfigurations) never looks stuck, and sensor frames lost with p = 0.2 never look like a
// dead sensor (the timeouts' false-alarm computation is in params.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using namespace mht;
using mht::test::dbl;
using mht::test::all_zero;
using mht::test::Rig;

template <class T>
class FaultDetectionTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, double>;
TYPED_TEST_SUITE(FaultDetectionTyped, NumberTypes);

constexpr int kDetectTicks = 20;  // 200 ms

// FOLLOW with the leader 0.6 m beyond the formation range: every wheel turns.
template <class T>
void drive_forward(Rig<T>& rig) {
    rig.leader_present = true;
    rig.leader_range = 1.6;
    rig.tick(ModeRequest::Follow);
    for (int i = 0; i < 150; ++i) rig.tick_with_frames();
    ASSERT_EQ(rig.out.status.mode, Mode::Follow);
    ASSERT_EQ(rig.out.status.fault, 0);
}

// Ticks from now until FAULT (the tick that reports it counts), or -1 within `limit`.
template <class T, class Spoil>
int ticks_to_fault(Rig<T>& rig, Spoil spoil, int limit = 100) {
    for (int i = 1; i <= limit; ++i) {
        spoil(rig, i);
        if (rig.tick_with_frames().status.mode == Mode::Fault) return i;
    }
    return -1;
}

// FAULT is final: zero voltages whatever the inputs do, until a reset.
template <class T>
void expect_latched_until_reset(Rig<T>& rig, FaultCode code) {
    for (int i = 0; i < 50; ++i) {
        const auto& out = rig.tick_with_frames();
        ASSERT_EQ(out.status.mode, Mode::Fault);
        ASSERT_EQ(out.status.fault, code);
        ASSERT_TRUE(all_zero(out));
    }
    rig.tick(ModeRequest::Reset);
    EXPECT_EQ(rig.out.status.mode, Mode::Idle);
    EXPECT_EQ(rig.out.status.fault, 0);
}

TYPED_TEST(FaultDetectionTyped, AWheelThatJamsWhileDrivingIsStuckWithin200ms) {
    for (int wheel : {2, 5, 8, 11}) {
        Rig<TypeParam> rig;
        drive_forward(rig);
        ASSERT_GT(std::abs(rig.rate[wheel]), 0.3) << "the wheel turns before the jam";
        const int n = ticks_to_fault(rig, [wheel](Rig<TypeParam>& r, int) {
            r.stuck_joint = wheel;
            r.stuck_hard = true;
        });
        // The jam happens in the plant after tick 0's voltages: tick 1 measures it.
        std::printf("wheel %d jammed: FAULT after %d ticks (%d ms)\n", wheel, n, n * 10);
        ASSERT_GT(n, 0);
        EXPECT_LE(n, kDetectTicks);
        EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::JointStuck, wheel));
        expect_latched_until_reset(rig, fault_code(FaultFamily::JointStuck, wheel));
    }
}

TYPED_TEST(FaultDetectionTyped, AKneeThatJamsDuringAReconfigurationIsStuckWithin200ms) {
    Rig<TypeParam> rig;
    rig.command_posture(0.409, 0.930);
    rig.tick(ModeRequest::Posture);
    for (int i = 0; i < 60; ++i) rig.tick();
    ASSERT_EQ(rig.out.status.mode, Mode::Posture);
    ASSERT_GT(std::abs(rig.rate[4]), 0.1) << "the knee is moving";
    int n = -1;
    for (int i = 1; i <= 100 && n < 0; ++i) {
        rig.stuck_joint = 4;
        rig.stuck_hard = true;
        if (rig.tick().status.mode == Mode::Fault) n = i;
    }
    std::printf("FR_knee jammed mid-reconfiguration: FAULT after %d ms\n", n * 10);
    ASSERT_GT(n, 0);
    EXPECT_LE(n, kDetectTicks);
    EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::JointStuck, 4));
    EXPECT_TRUE(all_zero(rig.out));
}

TYPED_TEST(FaultDetectionTyped, ReversingWheelsAndBigReconfigurationsNeverLookStuck) {
    Rig<TypeParam> rig;
    rig.leader_present = true;
    rig.command_posture(0.409, 0.930);
    rig.tick(ModeRequest::Follow);
    // 30 s: the leader swings between 0.4 m and 1.6 m and left and right (full reversals of
    // the wheels every 2 s), the posture flips between the extremes every 5 s.
    for (int i = 0; i < 3000; ++i) {
        const double t = i * 0.01;
        rig.leader_range = 1.0 + 0.6 * (std::fmod(t, 4.0) < 2.0 ? 1.0 : -1.0);
        rig.leader_bearing = 0.4 * std::sin(t * 1.3);
        if (i % 500 == 0) rig.command_posture(i % 1000 == 0 ? 0.30 : 0.50, i % 1000 == 0 ? 0.93 : 0.45);
        const auto& out = rig.tick_with_frames();
        ASSERT_NE(out.status.mode, Mode::Fault) << "t = " << t << " fault " << out.status.fault;
    }
}

TYPED_TEST(FaultDetectionTyped, AnEncoderDropoutNamesItsJointAtOnce) {
    for (int j : {0, 7, 11}) {
        Rig<TypeParam> rig;
        drive_forward(rig);
        const int n = ticks_to_fault(rig, [j](Rig<TypeParam>& r, int) { r.in.joints.value.valid[j] = false; });
        EXPECT_EQ(n, 1) << "the first frame saying so";
        EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::EncoderDropout, j));
        EXPECT_TRUE(all_zero(rig.out));
        rig.in.joints.value.valid[j] = true;  // the encoder is back: FAULT stays
        expect_latched_until_reset(rig, fault_code(FaultFamily::EncoderDropout, j));
    }
}

TYPED_TEST(FaultDetectionTyped, AnImuWhoseFramesStopIsADropoutWithin200ms) {
    Rig<TypeParam> rig;
    drive_forward(rig);
    // The IMU dies just after its last frame (age 1 ms at this tick): from now on the age
    // grows by a period per tick.
    const int n = ticks_to_fault(rig, [](Rig<TypeParam>& r, int) { r.in.imu.age_us += kControlPeriodUs; });
    std::printf("IMU frames stop: FAULT after %d ms\n", n * 10);
    ASSERT_GT(n, 0);
    EXPECT_LE(n, 14) << "stale once older than timeout.imu = 125 ms";
    EXPECT_GE(n, 12) << "but not before: 12 lost frames in a row are tolerated";
    EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::ImuDropout));
    rig.in.imu.age_us = 1000;
    expect_latched_until_reset(rig, fault_code(FaultFamily::ImuDropout));
}

TYPED_TEST(FaultDetectionTyped, ImplausibleImuSamplesAreIgnoredOnceAndAFaultWhenTheyPersist) {
    struct Case {
        const char* what;
        double gyro_x, accel_z;
    };
    for (const Case& c : {Case{"gyro spike 8 rad/s", 8.0, 9.80665}, Case{"gyro -30 rad/s", -30.0, 9.80665},
                          Case{"accel 0 (free fall)", 0.0, 0.0}, Case{"accel 60 m/s^2", 0.0, 60.0}}) {
        Rig<TypeParam> rig;
        drive_forward(rig);
        const double pitch = dbl(rig.out.telemetry.posture.pitch);
        // One bad sample, then good ones: no fault, the attitude does not jump.
        rig.in.imu.value.gyro[0] = num<TypeParam>(c.gyro_x);
        rig.in.imu.value.accel[2] = num<TypeParam>(c.accel_z);
        rig.tick_with_frames();
        rig.in.imu.value.gyro[0] = zero<TypeParam>();
        rig.in.imu.value.accel[2] = num<TypeParam>(9.80665);
        for (int i = 0; i < 30; ++i) rig.tick_with_frames();
        ASSERT_EQ(rig.out.status.mode, Mode::Follow) << c.what;
        EXPECT_NEAR(dbl(rig.out.telemetry.posture.pitch), pitch, 0.01) << c.what;
        // Persistent: InvalidInput within 200 ms.
        const int n = ticks_to_fault(rig, [&c](Rig<TypeParam>& r, int) {
            r.in.imu.value.gyro[0] = num<TypeParam>(c.gyro_x);
            r.in.imu.value.accel[2] = num<TypeParam>(c.accel_z);
        });
        std::printf("%s persistent: FAULT after %d ms\n", c.what, n * 10);
        ASSERT_GT(n, 0) << c.what;
        EXPECT_LE(n, kDetectTicks) << c.what;
        EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::InvalidInput)) << c.what;
        EXPECT_TRUE(all_zero(rig.out));
    }
}

// Sensor frames lost independently with p = 0.2: 8 joint streams (angles + rates per leg)
// and 2 IMU streams per 10 ms tick; a group's age is its oldest stream's, as in CanIo.
template <class T>
int faults_under_frame_loss(double timeout_s, int runs, int ticks, uint32_t seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution lost(0.2);
    int faults = 0;
    for (int run = 0; run < runs; ++run) {
        Rig<T> rig;
        Params<T> p = rig.step.params();
        p.timeout.joints = num<T>(timeout_s);
        p.timeout.imu = num<T>(timeout_s);
        EXPECT_TRUE(rig.step.set_params(p).ok());
        rig.leader_present = true;
        rig.leader_range = 1.3;
        rig.tick(ModeRequest::Follow);
        int since[10] = {};
        for (int i = 0; i < ticks; ++i) {
            for (int& s : since) s = lost(rng) ? s + 1 : 0;
            int joints = 0, imu = 0;
            for (int k = 0; k < 8; ++k) joints = std::max(joints, since[k]);
            imu = std::max(since[8], since[9]);
            rig.in.joints.age_us = static_cast<uint32_t>(joints) * kControlPeriodUs;
            rig.in.imu.age_us = static_cast<uint32_t>(imu) * kControlPeriodUs;
            rig.leader_range = 1.0 + 0.3 * std::sin(i * 0.005);
            if (rig.tick_with_frames().status.mode == Mode::Fault) {
                ++faults;
                break;
            }
        }
    }
    return faults;
}

TEST(FaultDetection, FrameLossOfTwentyPercentNeverFaultsTheSensors) {
    // Ten 60 s runs at the default 0.125 s: expected false faults 10 x 3.9e-5.
    EXPECT_EQ(faults_under_frame_loss<Q16>(0.125, 10, 6000, 1), 0);
    // The old 0.03 s timeouts (4 losses in a row): ~61 stale events per run, every run faults.
    EXPECT_EQ(faults_under_frame_loss<Q16>(0.03, 3, 6000, 2), 3);
}

}  // namespace
