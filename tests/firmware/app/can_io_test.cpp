// The firmware's CAN I/O layer (firmware/app/can_io.hpp): frames in -> StepInputs with ages,
// operator commands, parameter service; StepOutputs -> frames at their periods.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "firmware/app/can_io.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/frame_mac.hpp"

namespace {

using namespace mht;
using namespace mht::can;

Q16 q(double v) { return Q16::from_double(v); }

// The robot's command key and boot epoch in these tests (keyed() below).
constexpr security::SipHashKey kKey{{0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC, 0xFE, 0x01, 0x23,
                                     0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF}};
constexpr uint32_t kEpoch = 7;

CanIo& keyed(CanIo& io) {
    io.set_auth_key(kKey, kEpoch);
    return io;
}

// The other nodes of the bus: one transmitter, so each ID's alive counter advances.
struct Bus {
    CanTransmitter tx;
    uint32_t counter = 0;
    template <class M>
    CanFrame frame(const M& m, int instance = 0) {
        CanFrame f;
        EXPECT_TRUE(tx.encode(m, f, instance));
        return f;
    }
    // An operator command as the console sends it: the frame, then its AuthTag.
    template <class M>
    void command(CanIo& io, const M& m, uint32_t now) {
        const CanFrame f = frame(m);
        io.receive(f, now);
        CanFrame tags[2];
        const int n = security::make_auth_tags(kKey, kEpoch, f, ++counter, tags);
        for (int i = 0; i < n; ++i) io.receive(tags[i], now);
    }
    // A LeaderMeasurement as the vision node signs it (frame_mac.hpp), freshness as given.
    CanFrame leader(const LeaderMeasurementMsg& m, uint32_t freshness) {
        CanFrame f = frame(m);
        security::sign_frame(security::derive_node_key(kKey), security::kLeaderMacDomain, kEpoch, freshness, f);
        return f;
    }
    void sensors(CanIo& io, uint32_t now, double rate = 0.5, double accel_z = 9.81) {
        for (int leg = 0; leg < kLegCount; ++leg) {
            JointAnglesMsg a;
            JointRatesMsg r;
            for (int k = 0; k < 3; ++k) {
                a.valid[k] = true;
                a.angle[k] = q(0.1 * (leg * 3 + k));
                r.rate[k] = q(rate);
            }
            io.receive(frame(a, leg), now);
            io.receive(frame(r, leg), now);
        }
        ImuGyroMsg g;
        ImuAccelMsg acc;
        acc.accel[2] = q(accel_z);
        io.receive(frame(g), now);
        io.receive(frame(acc), now);
    }
};

TEST(CanIo, EverythingAbsentBeforeAnyFrame) {
    CanIo io;
    StepInputs<Q16> in;
    io.fill_inputs(in, 1000);
    EXPECT_FALSE(in.joints.present);
    EXPECT_FALSE(in.imu.present);
    EXPECT_FALSE(in.leader.present);
    EXPECT_EQ(in.command_age_us, UINT32_MAX);
    EXPECT_FALSE(in.command.estop);
}

TEST(CanIo, SensorGroupsArePresentWithTheirValuesAndAges) {
    CanIo io;
    Bus bus;
    bus.sensors(io, 10000, 0.5, 9.81);
    EXPECT_TRUE(io.take_tick_marker());
    EXPECT_FALSE(io.take_tick_marker());  // once per ImuAccel
    StepInputs<Q16> in;
    io.fill_inputs(in, 13000);
    ASSERT_TRUE(in.joints.present);
    ASSERT_TRUE(in.imu.present);
    EXPECT_EQ(in.joints.age_us, 3000u);
    EXPECT_EQ(in.imu.age_us, 3000u);
    EXPECT_NEAR(in.joints.value.angle[7].to_double(), 0.7, 1e-4);  // 0.1 mrad step
    EXPECT_NEAR(in.joints.value.rate[11].to_double(), 0.5, 1e-3);
    EXPECT_TRUE(in.joints.value.valid[5]);
    EXPECT_NEAR(in.imu.value.accel[2].to_double(), 9.81, 2e-3);
}

TEST(CanIo, OneSilentLegMakesTheWholeJointGroupAge) {
    CanIo io;
    Bus bus;
    bus.sensors(io, 0);
    // Later, every leg but RR reports again.
    for (int leg = 0; leg < 3; ++leg) {
        io.receive(bus.frame(JointAnglesMsg{}, leg), 50000);
        io.receive(bus.frame(JointRatesMsg{}, leg), 50000);
    }
    StepInputs<Q16> in;
    io.fill_inputs(in, 60000);
    EXPECT_EQ(in.joints.age_us, 60000u);  // RR's frames are the oldest
}

TEST(CanIo, LeaderSequenceCountsAcceptedFramesAndQualityIsSixteenths) {
    CanIo io;
    keyed(io);
    Bus bus;
    StepInputs<Q16> in;
    uint32_t previous = 0;
    for (uint32_t i = 0; i < 7; ++i) {
        LeaderMeasurementMsg m;
        m.range = q(1.2);
        m.quality = 12;
        m.age = 5;
        // Freshness 1..7 around the firmware's counter 0 (no tick yet): each one newer.
        ASSERT_EQ(io.receive(bus.leader(m, i + 1), 1000u * i), RxStatus::Accepted);
        io.fill_inputs(in, 1000u * i);
        if (i > 0) EXPECT_EQ(in.leader.value.sequence - previous, 1u) << i;
        previous = in.leader.value.sequence;
    }
    EXPECT_EQ(io.leader_auth_counts().accepted, 7u);
    EXPECT_NEAR(in.leader.value.range.to_double(), 1.2, 1e-3);
    EXPECT_EQ(in.leader.value.quality, 12 * 17);
}

TEST(CanIo, LeaderAgeIsExposureToSendPlusTimeSinceReceipt) {
    CanIo io;
    keyed(io);
    Bus bus;
    LeaderMeasurementMsg m;
    m.quality = 6;
    m.age = 5;  // 8 ms steps: 40 ms
    io.receive(bus.leader(m, 1), 100000);
    StepInputs<Q16> in;
    io.fill_inputs(in, 112000);
    ASSERT_TRUE(in.leader.present);
    EXPECT_EQ(in.leader.age_us, 40000u + 12000u);
}

TEST(CanIo, OnlySetpointsAndHeartbeatsFeedTheCommandAge) {
    CanIo io;
    keyed(io);
    Bus bus;
    StepInputs<Q16> in;
    bus.sensors(io, 1000);  // sensors never feed it
    io.fill_inputs(in, 2000);
    EXPECT_EQ(in.command_age_us, UINT32_MAX);
    bus.command(io, OperatorHeartbeatMsg{}, 5000);
    io.fill_inputs(in, 8000);
    EXPECT_EQ(in.command_age_us, 3000u);
    FormationSetpointMsg f;
    f.range = q(1.5);
    f.bearing = q(0.2);
    f.turn_override = true;
    bus.command(io, f, 9000);
    io.fill_inputs(in, 10000);
    EXPECT_EQ(in.command_age_us, 1000u);
    EXPECT_NEAR(in.command.range_d.to_double(), 1.5, 1e-3);
    EXPECT_NEAR(in.command.bearing_d.to_double(), 0.2, 1e-4);
    EXPECT_TRUE(in.command.turn_override);
    PostureSetpointMsg p;
    p.height = q(0.41);
    p.wheel_separation = q(0.7);
    p.pitch = q(0.05);
    bus.command(io, p, 11000);
    io.fill_inputs(in, 11000);
    EXPECT_EQ(in.command_age_us, 0u);
    EXPECT_NEAR(in.command.posture.height.to_double(), 0.41, 2e-4);
    EXPECT_NEAR(in.command.posture.wheel_separation.to_double(), 0.7, 2e-4);
    EXPECT_NEAR(in.command.posture.pitch.to_double(), 0.05, 2e-4);
}

TEST(CanIo, EstopLatchesUntilResetAndModeRequestsAreEvents) {
    CanIo io;
    keyed(io);
    Bus bus;
    StepInputs<Q16> in;
    ModeRequestMsg follow;
    follow.mode = ModeRequest::Follow;
    bus.command(io, follow, 0);
    io.fill_inputs(in, 0);
    EXPECT_EQ(in.command.mode_request, ModeRequest::Follow);
    io.fill_inputs(in, 10000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);  // handed over once

    io.receive(bus.frame(EstopMsg{}), 20000);
    for (uint32_t t = 20000; t < 100000; t += 10000) {
        io.fill_inputs(in, t);
        EXPECT_TRUE(in.command.estop);
    }
    ModeRequestMsg reset;
    reset.mode = ModeRequest::Reset;
    bus.command(io, reset, 100000);
    io.fill_inputs(in, 100000);
    EXPECT_FALSE(in.command.estop);
    EXPECT_EQ(in.command.mode_request, ModeRequest::Reset);
}

TEST(CanIo, ARejectedFrameIsNeverActedOnButCounted) {
    CanIo io;
    Bus bus;
    CanFrame f = bus.frame(EstopMsg{});
    f.data[0] ^= 0x01;  // CRC broken
    EXPECT_EQ(io.receive(f, 0), RxStatus::BadCrc);
    CanFrame shortened = bus.frame(EstopMsg{});
    shortened.dlc = 1;
    EXPECT_EQ(io.receive(shortened, 0), RxStatus::BadLength);
    StepInputs<Q16> in;
    io.fill_inputs(in, 0);
    EXPECT_FALSE(in.command.estop);
    EXPECT_EQ(io.rx_errors().get(RxStatus::BadCrc), 1u);
    EXPECT_EQ(io.rx_errors().get(RxStatus::BadLength), 1u);
}

// Decodes what the firmware sent.
std::vector<RxResult> decode_all(CanReceiver& monitor, const CanFrame* frames, int n) {
    std::vector<RxResult> out;
    for (int i = 0; i < n; ++i) out.push_back(monitor.decode(frames[i], 0));
    return out;
}

TEST(CanIo, ParameterWritesAreValidatedAndReadBack) {
    ControlStep<Q16> step(default_params<Q16>());
    CanIo io;
    keyed(io);
    io.use_posture_default(step.params().posture_default);
    Bus bus;
    const int kp = find_param_field<Q16>("lf.kp_x");
    ASSERT_GE(kp, 0);
    ParamWriteMsg w;
    w.param_id = static_cast<uint8_t>(kp);
    w.value = q(2.5);
    bus.command(io, w, 0);
    w.value = q(1000.0);  // above its max (100)
    bus.command(io, w, 0);
    ParamWriteMsg unknown;
    unknown.param_id = 250;
    bus.command(io, unknown, 0);
    ParamReadMsg r;
    r.param_id = static_cast<uint8_t>(kp);
    io.receive(bus.frame(r), 0);
    // Queued on receipt, applied between ticks: nothing changes before serve_params().
    EXPECT_NEAR(step.params().lf.kp_x.to_double(), default_params<double>().lf.kp_x, 1e-4);
    io.serve_params(step);

    EXPECT_NEAR(step.params().lf.kp_x.to_double(), 2.5, 1e-4);
    CanReceiver monitor(kAllNodes);
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames);
    const std::vector<RxResult> got = decode_all(monitor, frames, n);
    std::vector<ParamReadbackMsg> rb;
    for (const RxResult& g : got) {
        ParamReadbackMsg m;
        if (g.read(m)) rb.push_back(m);
    }
    ASSERT_EQ(rb.size(), 4u);
    EXPECT_EQ(rb[0].status, can::ParamStatus::Ok);
    EXPECT_NEAR(rb[0].value.to_double(), 2.5, 1e-4);
    EXPECT_EQ(rb[1].status, can::ParamStatus::OutOfRange);
    EXPECT_NEAR(rb[1].value.to_double(), 2.5, 1e-4);  // the value in force stays
    EXPECT_EQ(rb[2].status, can::ParamStatus::UnknownParam);
    EXPECT_EQ(rb[2].param_id, 250);
    EXPECT_EQ(rb[3].status, can::ParamStatus::Ok);
    EXPECT_NEAR(rb[3].value.to_double(), 2.5, 1e-4);
}

TEST(CanIo, OutputsAtTheirPeriodsVoltagesLastInLegOrder) {
    CanIo io;
    StepOutputs<Q16> out;
    for (int j = 0; j < kJointCount; ++j) out.voltage[j] = q(0.25 * (j - 6));
    out.status.mode = Mode::Follow;
    out.status.fault = 0x0503;
    int status_frames = 0, telemetry_frames = 0;
    CanReceiver monitor(kAllNodes);
    for (int tick = 0; tick < 20; ++tick) {
        CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io.make_frames(out, 123, frames, CanIo::kMaxTxFrames);
        const std::vector<RxResult> got = decode_all(monitor, frames, n);
        ASSERT_GE(n, 4);
        for (int leg = 0; leg < kLegCount; ++leg) {
            JointVoltageCmdMsg v;
            ASSERT_TRUE(got[static_cast<size_t>(n - 4 + leg)].read(v));
            EXPECT_EQ(got[static_cast<size_t>(n - 4 + leg)].instance, leg);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(v.voltage[k].to_double(), 0.25 * (leg * 3 + k - 6), 1e-3);
        }
        for (const RxResult& g : got) {
            FirmwareStatusMsg s;
            if (g.read(s)) {
                ++status_frames;
                EXPECT_EQ(s.mode, Mode::Follow);
                EXPECT_EQ(s.fault, 0x0503);
                EXPECT_EQ(s.loop_time, 123);
            }
            if (g.kind == Kind::TelemetryFollow && g.accepted()) ++telemetry_frames;
        }
    }
    EXPECT_EQ(status_frames, 2);      // 100 ms over 200 ms
    EXPECT_EQ(telemetry_frames, 10);  // 20 ms over 200 ms
    io.set_report_every_tick(true);
    CanFrame frames[CanIo::kMaxTxFrames];
    // Status, rx errors, auth errors, auth session and its tag, FirmwareFrameAuth; telemetry
    // (3 + a rate-command frame per leg); FreshnessSync (the 21st tick: due in the first and
    // every 10th after); voltages.
    EXPECT_EQ(io.make_frames(out, 0, frames, CanIo::kMaxTxFrames), 6 + 3 + 4 + 1 + 4);
}

}  // namespace

namespace {

// Every joint's rate command reaches the bus, one frame per leg (instance = leg), at the
// telemetry's quantum (1 mrad/s); beyond the signal's range it is clamped, not wrapped.
TEST(CanIo, TelemetryCarriesEveryJointsRateCommand) {
    CanIo io;
    io.set_report_every_tick(true);
    StepOutputs<Q16> out;
    for (int j = 0; j < kJointCount; ++j) out.telemetry.joint_rate_cmd[j] = q(0.37 * (j - 5) + 0.0004);
    out.telemetry.joint_rate_cmd[11] = q(40.0);  // above the signal's 32.767 rad/s
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(out, 0, frames, CanIo::kMaxTxFrames);
    CanReceiver monitor(kAllNodes);
    double got[kJointCount];
    int legs_seen = 0;
    for (const RxResult& g : decode_all(monitor, frames, n)) {
        TelemetryRateCmdMsg m;
        if (!g.read(m)) continue;
        legs_seen |= 1 << g.instance;
        for (int k = 0; k < kJointsPerLeg; ++k) got[g.instance * kJointsPerLeg + k] = m.rate_cmd[k].to_double();
    }
    ASSERT_EQ(legs_seen, 0x0F);
    for (int j = 0; j < 11; ++j) EXPECT_NEAR(got[j], 0.37 * (j - 5) + 0.0004, 0.0005 + 1e-5) << j;
    EXPECT_NEAR(got[11], 32.767, 1e-4);
}

}  // namespace
