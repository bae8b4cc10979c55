// mht_tracker track --can IFACE --key FILE: the CAN sink signs LeaderMeasurement
// (firmware/security/leader_auth.hpp) from what it reads on the bus, here a fake bus fed by the
// firmware's own transmit path (CanIo: its FirmwareAuthSession, FreshnessSync and
// JointVoltageCmd frames, exactly as the MCU sends them). Requirements: once synced, every
// frame the sink sends is accepted by the firmware (LeaderVerifier behind CanIo::receive) and
// the measurement reaches the step; before any FreshnessSync nothing is sent (a keyed firmware
// would count an unsigned frame as forged); frames signed under another key are refused; a
// tracker faster than the firmware's tick sends one measurement a tick, all accepted.
#include <deque>
#include <vector>

#include <gtest/gtest.h>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_catalogue.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/vision/can_measurement_sink.hpp"

namespace mht::vision::test {
namespace {

// An epoch above FreshnessSync's 8 bits: the sink must take the rest from FirmwareAuthSession.
constexpr uint32_t kEpoch = 0x12345;
constexpr uint32_t kPeriodUs = 10000;
constexpr security::SipHashKey kOtherKey{{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}};

struct FakeBus : CanFrameOutput, CanFrameInput {
    std::deque<can::CanFrame> incoming;
    std::vector<can::CanFrame> sent;
    void send(const can::CanFrame& frame, double) override { sent.push_back(frame); }
    bool poll(can::CanFrame& frame) override {
        if (incoming.empty()) return false;
        frame = incoming.front();
        incoming.pop_front();
        return true;
    }
};

// The firmware: a CanIo keyed like the robot.
struct Firmware {
    CanIo io;
    Firmware(const security::SipHashKey& key, uint32_t epoch) { io.set_auth_key(key, epoch); }
    // One tick's frames (every joint 1 V), as make_frames() sends them.
    std::vector<can::CanFrame> tick(uint32_t now_us) {
        StepOutputs<Q16> out{};
        for (Q16& v : out.voltage) v = Q16::from_double(1.0);
        can::CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io.make_frames(out, 0, frames, CanIo::kMaxTxFrames, now_us);
        return std::vector<can::CanFrame>(frames, frames + n);
    }
    std::vector<can::CanFrame> session() {
        can::CanFrame frames[2];
        io.make_auth_session(frames);
        return {frames[0], frames[1]};
    }
};

TrackerMeasurement measurement(int i) {
    TrackerMeasurement m;
    m.frame = i;
    m.t = i / 100.0;
    m.range_m = 1.5 + 0.01 * i;
    m.bearing_rad = 0.1;
    m.quality = 200;
    m.latency_s = 0.004;
    return m;
}

bool has(const std::vector<can::CanFrame>& frames, uint16_t id) {
    for (const can::CanFrame& f : frames)
        if (f.id == id) return true;
    return false;
}

TEST(CanMeasurementSinkSigning, SyncedFramesAreAcceptedByTheFirmware) {
    Firmware fw(hostcan::kDevelopmentKey, kEpoch);
    FakeBus bus;
    int announced = 0;
    CanMeasurementSink sink(bus, bus, hostcan::kDevelopmentKey, [&] { ++announced; });
    uint32_t now = 0;
    for (const can::CanFrame& f : fw.session()) bus.incoming.push_back(f);  // the boot announcement
    bool saw_sync = false;
    int first_sent_tick = -1;
    for (int t = 0; t < 100; ++t) {
        const std::vector<can::CanFrame> frames = fw.tick(now += kPeriodUs);
        saw_sync = saw_sync || has(frames, can::can_id::FreshnessSync);
        for (const can::CanFrame& f : frames) bus.incoming.push_back(f);
        const std::size_t before = bus.sent.size();
        sink.publish(measurement(t));
        if (bus.sent.size() > before && first_sent_tick < 0) first_sent_tick = t;
        for (std::size_t i = before; i < bus.sent.size(); ++i) fw.io.receive(bus.sent[i], now + 2000);
        if (bus.sent.size() > before) {
            StepInputs<Q16> in;
            fw.io.fill_inputs(in, now + 3000);
            ASSERT_TRUE(in.leader.present) << "tick " << t;
            EXPECT_NEAR(in.leader.value.range.to_double(), measurement(t).range_m, 0.002 + 1e-5) << "tick " << t;
        }
    }
    ASSERT_TRUE(saw_sync) << "the firmware sent no FreshnessSync in 1 s";
    // A FreshnessSync goes out within the firmware's first ticks: from then on every tick's
    // measurement is sent (at most 10 ticks, 100 ms, lost at start-up).
    ASSERT_GE(first_sent_tick, 0) << "the sink never synced";
    EXPECT_LE(first_sent_tick, 10);
    EXPECT_EQ(bus.sent.size() + sink.unsent_unsynced(), 100u);
    EXPECT_EQ(bus.sent.size(), static_cast<std::size_t>(100 - first_sent_tick));
    EXPECT_EQ(fw.io.leader_auth_counts().accepted, bus.sent.size());
    EXPECT_EQ(fw.io.leader_auth_counts().forged, 0u);
    EXPECT_EQ(fw.io.leader_auth_counts().replayed, 0u);
    EXPECT_EQ(announced, 1) << "the 'now signing' notice comes once";
    for (const can::CanFrame& f : bus.sent) {
        EXPECT_EQ(f.id, can::can_id::LeaderMeasurement);
        EXPECT_NE(f.data[0] | f.data[1] | f.data[2], 0) << "a signed frame has a MAC";  // 2^-24 chance
    }
}

TEST(CanMeasurementSinkSigning, ATrackerFasterThanTheTickSendsOneAcceptedFrameATick) {
    // An image folder tracks at hundreds of frames per second: 4 measurements per 10 ms tick.
    // Signing each would run the freshness 3 a tick ahead of the firmware's counter and out
    // of its window ([own - 8, own + 7]) within 3 ticks.
    Firmware fw(hostcan::kDevelopmentKey, kEpoch);
    FakeBus bus;
    CanMeasurementSink sink(bus, bus, hostcan::kDevelopmentKey);
    for (const can::CanFrame& f : fw.session()) bus.incoming.push_back(f);
    uint32_t now = 0;
    int ticks_with_a_frame = 0;
    for (int t = 0; t < 100; ++t) {
        for (const can::CanFrame& f : fw.tick(now += kPeriodUs)) bus.incoming.push_back(f);
        const std::size_t before = bus.sent.size();
        for (int k = 0; k < 4; ++k) sink.publish(measurement(4 * t + k));
        ASSERT_LE(bus.sent.size() - before, 1u) << "tick " << t;
        ticks_with_a_frame += bus.sent.size() > before;
        for (std::size_t i = before; i < bus.sent.size(); ++i) fw.io.receive(bus.sent[i], now + 2000);
    }
    EXPECT_GE(ticks_with_a_frame, 90) << "one a tick once synced (at most 10 ticks to the first sync)";
    EXPECT_EQ(fw.io.leader_auth_counts().accepted, bus.sent.size());
    EXPECT_EQ(fw.io.leader_auth_counts().forged, 0u);
    EXPECT_EQ(fw.io.leader_auth_counts().replayed, 0u);
    EXPECT_EQ(sink.unsent_same_tick(), 3u * bus.sent.size());
}

TEST(CanMeasurementSinkSigning, NothingIsSentBeforeAFreshnessSync) {
    Firmware fw(hostcan::kDevelopmentKey, kEpoch);
    FakeBus bus;
    int announced = 0;
    CanMeasurementSink sink(bus, bus, hostcan::kDevelopmentKey, [&] { ++announced; });
    // Only the unauthenticated epoch hint and frames that are neither FreshnessSync nor
    // JointVoltageCmd_FL: no counter to sign with.
    for (const can::CanFrame& f : fw.session()) bus.incoming.push_back(f);
    for (int t = 0; t < 30; ++t) {
        for (const can::CanFrame& f : fw.tick((t + 1) * kPeriodUs))
            if (f.id != can::can_id::FreshnessSync && f.id != can::can_id::JointVoltageCmd_FL)
                bus.incoming.push_back(f);
        sink.publish(measurement(t));
    }
    EXPECT_TRUE(bus.sent.empty());
    EXPECT_EQ(sink.unsent_unsynced(), 30u);
    EXPECT_FALSE(sink.synced());
    EXPECT_EQ(announced, 0);
}

TEST(CanMeasurementSinkSigning, AWrongKeyNeverSyncsOnTheGenuineBus) {
    Firmware fw(hostcan::kDevelopmentKey, kEpoch);
    FakeBus bus;
    CanMeasurementSink sink(bus, bus, kOtherKey);
    for (const can::CanFrame& f : fw.session()) bus.incoming.push_back(f);
    for (int t = 0; t < 50; ++t) {
        for (const can::CanFrame& f : fw.tick((t + 1) * kPeriodUs)) bus.incoming.push_back(f);
        sink.publish(measurement(t));
    }
    EXPECT_TRUE(bus.sent.empty()) << "the FreshnessSync's MAC does not verify under another key";
    EXPECT_EQ(sink.unsent_unsynced(), 50u);
}

TEST(CanMeasurementSinkSigning, FramesSignedUnderAnotherKeyAreRefused) {
    // The sink follows a bus keyed like itself (kOtherKey) in lock-step with the robot's
    // firmware (same epoch and ticks, so the freshness is right); the robot refuses every frame.
    Firmware robot(hostcan::kDevelopmentKey, kEpoch);
    Firmware other(kOtherKey, kEpoch);
    FakeBus bus;
    CanMeasurementSink sink(bus, bus, kOtherKey);
    for (const can::CanFrame& f : other.session()) bus.incoming.push_back(f);
    uint32_t now = 0;
    for (int t = 0; t < 50; ++t) {
        now += kPeriodUs;
        robot.tick(now);
        for (const can::CanFrame& f : other.tick(now)) bus.incoming.push_back(f);
        const std::size_t before = bus.sent.size();
        sink.publish(measurement(t));
        for (std::size_t i = before; i < bus.sent.size(); ++i) {
            robot.io.receive(bus.sent[i], now + 2000);
            other.io.receive(bus.sent[i], now + 2000);
        }
        StepInputs<Q16> in;
        robot.io.fill_inputs(in, now + 3000);
        ASSERT_FALSE(in.leader.present) << "tick " << t << ": a wrong key's measurement reached the step";
    }
    ASSERT_GE(bus.sent.size(), 40u) << "the sink synced to its own key's bus";
    EXPECT_EQ(other.io.leader_auth_counts().accepted, bus.sent.size()) << "they are well formed under their key";
    EXPECT_EQ(robot.io.leader_auth_counts().accepted, 0u);
    EXPECT_EQ(robot.io.leader_auth_counts().forged, bus.sent.size());
}

}  // namespace
}  // namespace mht::vision::test
