// CAN bus-off in the control step (StepInputs::bus_off): while the controller is off, stale
// sensors are the bus's doing (no latched sensor fault), voltages are 0 and the mode is held;
// a bus-off shorter than the command watchdog is ridden through (FOLLOW resumes), a longer one
// ends in the command watchdog's safe stop. The CanIo side (the event counter in
// FirmwareStatus) is at the end.
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_receiver.hpp"
#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using namespace mht;
using mht::test::all_zero;
using mht::test::Rig;

template <class T>
class BusOffTyped : public ::testing::Test {};
using NumberTypes = ::testing::Types<Q16, double>;
TYPED_TEST_SUITE(BusOffTyped, NumberTypes);

// FOLLOW with a leader 1 m ahead, frames every 3 ticks.
template <class T>
void start_following(Rig<T>& rig) {
    rig.leader_present = true;
    rig.tick(ModeRequest::Follow);
    for (int i = 0; i < 100; ++i) rig.tick_with_frames();
    ASSERT_EQ(rig.out.status.mode, Mode::Follow);
}

// One bus-off tick: nothing arrives, so every age grows by a period.
template <class T>
const StepOutputs<T>& bus_off_tick(Rig<T>& rig) {
    rig.in.bus_off = true;
    rig.in.joints.age_us += kControlPeriodUs;
    rig.in.imu.age_us += kControlPeriodUs;
    rig.in.command_age_us += kControlPeriodUs;
    rig.leader_age_us += kControlPeriodUs;
    return rig.tick();
}

// The bus is back: frames flow again.
template <class T>
void recover(Rig<T>& rig) {
    rig.in.bus_off = false;
    rig.in.joints.age_us = 1000;
    rig.in.imu.age_us = 1000;
    rig.in.command_age_us = 0;
    rig.leader_age_us = 40000;
}

TYPED_TEST(BusOffTyped, AShortBusOffIsRiddenThroughAndFollowResumes) {
    Rig<TypeParam> rig;
    start_following(rig);
    // 0.4 s off: longer than every sensor timeout and the leader timeout, shorter than the
    // 0.5 s command watchdog (the last heartbeat was just before).
    bool saw_leader_lost = false;
    for (int i = 0; i < 40; ++i) {
        const auto& out = bus_off_tick(rig);
        ASSERT_NE(out.status.mode, Mode::Fault) << "tick " << i;
        ASSERT_EQ(out.status.fault, 0) << "tick " << i;
        ASSERT_TRUE(all_zero(out)) << "tick " << i;
        saw_leader_lost = saw_leader_lost || out.status.mode == Mode::LeaderLost;
    }
    EXPECT_TRUE(saw_leader_lost) << "no leader for 0.4 s > timeout.leader";
    recover(rig);
    rig.leader_range = 1.5;  // 0.5 m behind: FOLLOW must drive the wheels
    int follow_tick = -1;
    for (int i = 0; i < 50 && follow_tick < 0; ++i) {
        if (rig.tick_with_frames().status.mode == Mode::Follow) follow_tick = i;
        ASSERT_EQ(rig.out.status.fault, 0);
    }
    ASSERT_GE(follow_tick, 0);
    EXPECT_LE(follow_tick, 3) << "FOLLOW again with the first new leader frame";
    for (int i = 0; i < 20; ++i) rig.tick_with_frames();
    EXPECT_EQ(rig.out.status.mode, Mode::Follow);
    EXPECT_FALSE(all_zero(rig.out)) << "driving again";
}

TYPED_TEST(BusOffTyped, ABusOffLongerThanTheWatchdogIsTheWatchdogsSafeStop) {
    Rig<TypeParam> rig;
    start_following(rig);
    int fault_tick = -1;
    for (int i = 0; i < 80; ++i) {
        const auto& out = bus_off_tick(rig);
        ASSERT_TRUE(all_zero(out));
        if (fault_tick < 0 && out.status.mode == Mode::Fault) fault_tick = i;
    }
    ASSERT_GE(fault_tick, 0);
    // command_age_us passes 0.5 s in the 50th tick (age 10 ms x 51 > 500 ms).
    EXPECT_EQ(fault_tick, 50);
    EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::CommandWatchdog));
    recover(rig);
    for (int i = 0; i < 20; ++i) {
        const auto& out = rig.tick_with_frames();
        EXPECT_EQ(out.status.mode, Mode::Fault) << "latched";
        EXPECT_TRUE(all_zero(out));
    }
    rig.tick(ModeRequest::Reset);
    EXPECT_EQ(rig.out.status.mode, Mode::Idle);
    EXPECT_EQ(rig.out.status.fault, 0);
}

TYPED_TEST(BusOffTyped, FramesStraggleInAfterRecoveryWithoutAFault) {
    Rig<TypeParam> rig;
    start_following(rig);
    for (int i = 0; i < 20; ++i) bus_off_tick(rig);
    // Back on the bus, but this tick only the IMU arrived; the joints come one tick later.
    recover(rig);
    rig.in.joints.age_us = 210000;
    const auto& first = rig.tick();
    EXPECT_NE(first.status.mode, Mode::Fault);
    EXPECT_TRUE(all_zero(first)) << "no fresh joint feedback yet: nothing to drive on";
    rig.in.joints.age_us = 1000;
    for (int i = 0; i < 30; ++i) rig.tick_with_frames();
    EXPECT_EQ(rig.out.status.mode, Mode::Follow);
    EXPECT_EQ(rig.out.status.fault, 0);
}

TYPED_TEST(BusOffTyped, ASensorStillSilentAfterRecoveryIsItsOwnFault) {
    Rig<TypeParam> rig;
    start_following(rig);
    for (int i = 0; i < 20; ++i) bus_off_tick(rig);
    recover(rig);
    const uint32_t timeout = seconds_to_us(rig.step.params().timeout.imu);
    rig.in.imu.age_us = 200000;  // the IMU died during the bus-off
    int fault_tick = -1;
    for (int i = 0; i < 40 && fault_tick < 0; ++i) {
        rig.in.imu.age_us += kControlPeriodUs;
        if (rig.tick_with_frames().status.mode == Mode::Fault) fault_tick = i;
    }
    ASSERT_GE(fault_tick, 0);
    EXPECT_EQ(rig.out.status.fault, fault_code(FaultFamily::ImuDropout));
    // Excused for one IMU timeout after the bus came back, not longer.
    EXPECT_LE(static_cast<uint32_t>(fault_tick) * kControlPeriodUs, timeout);
    EXPECT_GE(static_cast<uint32_t>(fault_tick + 1) * kControlPeriodUs, timeout);
}

TYPED_TEST(BusOffTyped, IdleStaysIdleThroughABusOff) {
    Rig<TypeParam> rig;
    for (int i = 0; i < 10; ++i) rig.tick();
    for (int i = 0; i < 100; ++i) {
        const auto& out = bus_off_tick(rig);
        ASSERT_EQ(out.status.mode, Mode::Idle);
        ASSERT_EQ(out.status.fault, 0);
    }
}

// Boot is a bus arrival too: the operator's first request may come before every sensor has
// been heard from (frames lost, a node still booting).
TYPED_TEST(BusOffTyped, AtBootASensorHasOneTimeoutToBeHeardFrom) {
    Rig<TypeParam> rig;
    rig.in.joints.present = false;
    rig.in.imu.present = false;
    const auto& first = rig.tick(ModeRequest::Posture);
    EXPECT_EQ(first.status.mode, Mode::Posture);
    EXPECT_EQ(first.status.fault, 0);
    EXPECT_TRUE(all_zero(first)) << "nothing to drive on yet";
    rig.tick();
    rig.in.joints.present = true;  // both arrive in the third tick
    rig.in.imu.present = true;
    for (int i = 0; i < 30; ++i) rig.tick();
    EXPECT_EQ(rig.out.status.mode, Mode::Posture);
    EXPECT_EQ(rig.out.status.fault, 0);

    // A sensor that never speaks: its fault once the timeout since boot has passed.
    Rig<TypeParam> silent;
    silent.in.imu.present = false;
    int fault_tick = -1;
    for (int i = 0; i < 30 && fault_tick < 0; ++i) {
        if (silent.tick(i == 0 ? ModeRequest::Posture : ModeRequest::None).status.mode == Mode::Fault) fault_tick = i;
    }
    EXPECT_EQ(silent.out.status.fault, fault_code(FaultFamily::ImuDropout));
    EXPECT_GE(fault_tick, 12);
    EXPECT_LE(fault_tick, 13);
}

// ---- CanIo: the HAL's bus state reaches the step and the status report ----

TEST(CanIoBusOff, TheLevelReachesTheStepAndEachEntryIsCountedInTheStatusFrame) {
    CanIo io;
    io.set_report_every_tick(true);
    StepInputs<Q16> in;
    io.fill_inputs(in, 0);
    EXPECT_FALSE(in.bus_off);

    can::CanReceiver op(static_cast<uint16_t>(1u << static_cast<int>(can::Node::OPERATOR)));
    auto status_count = [&](uint32_t now) {
        StepOutputs<Q16> out;
        can::CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io.make_frames(out, 0, frames, CanIo::kMaxTxFrames);
        for (int i = 0; i < n; ++i) {
            const can::RxResult r = op.decode(frames[i], now);
            can::FirmwareStatusMsg s;
            if (r.read(s)) return static_cast<int>(s.bus_off_count);
        }
        return -1;
    };
    EXPECT_EQ(status_count(0), 0);

    io.set_bus_off(true, 1000);
    io.set_bus_off(true, 11000);  // still the same event
    io.fill_inputs(in, 11000);
    EXPECT_TRUE(in.bus_off);
    EXPECT_EQ(io.bus_off_events(), 1u);
    EXPECT_EQ(io.bus_off_since_us(), 1000u);
    EXPECT_EQ(status_count(11000), 1);
    io.set_bus_off(false, 21000);
    io.fill_inputs(in, 21000);
    EXPECT_FALSE(in.bus_off);
    EXPECT_EQ(status_count(21000), 1) << "recovery is not an event";

    for (int k = 0; k < 20; ++k) {
        io.set_bus_off(true, 30000u + 20000u * static_cast<uint32_t>(k));
        io.set_bus_off(false, 40000u + 20000u * static_cast<uint32_t>(k));
    }
    EXPECT_EQ(io.bus_off_events(), 21u);
    EXPECT_EQ(status_count(500000), 15) << "4-bit signal saturates";
}

}  // namespace
