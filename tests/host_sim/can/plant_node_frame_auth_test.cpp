// Issue 18 item 4, the joint nodes: JointVoltageCmd carries a 24-bit MAC and a 4-bit freshness
// (firmware/security/actuation_verifier.hpp), checked by each leg's node (PlantNode: the actuator
// side of mht_sim's in-process plant and of mht_plant). With E2E alone an attacker's frame with
// the next alive counter was accepted and the genuine one then refused as repeated; here the
// forged frame is refused and the genuine one still taken, replays are refused, a leg holds its
// last good command and drops to 0 V after the 50 ms timeout when only bad frames come, and
// the nodes follow the firmware through long gaps and a reboot (FreshnessSync).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/security/frame_mac.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/plant_node.hpp"
#include "tests/host_sim/can/signed_firmware.hpp"

namespace {

using mht::Q16;
using mht::hostcan::PlantNode;
using mht::hostcan::test::SignedFirmware;
namespace can = mht::can;
namespace security = mht::security;

constexpr uint32_t kPeriodUs = 10000;
constexpr int kFl = 0;

double fl_hip(const PlantNode& node) { return node.outputs().voltage[0].to_double(); }

can::CanFrame fl_frame(const std::vector<can::CanFrame>& frames) {
    for (const can::CanFrame& f : frames)
        if (f.id == can::can_id::JointVoltageCmd_FL) return f;
    ADD_FAILURE() << "no JointVoltageCmd_FL in the tick";
    return {};
}

// One tick of the firmware's frames into the node.
std::vector<can::CanFrame> run_tick(PlantNode& node, SignedFirmware& fw, double volts, uint32_t now) {
    const std::vector<can::CanFrame> frames = fw.tick(volts, now);
    node.begin_tick();
    for (const can::CanFrame& f : frames) node.receive(f, now);
    node.expire_voltages(now);
    return frames;
}

// 20 ticks of `volts` from the firmware: the node is synchronised; the last tick's frames.
std::vector<can::CanFrame> settle(PlantNode& node, SignedFirmware& fw, double volts, uint32_t& now) {
    std::vector<can::CanFrame> last;
    for (int t = 0; t < 20; ++t) last = run_tick(node, fw, volts, now += kPeriodUs);
    return last;
}

// An attacker's JointVoltageCmd_FL for the freshness after `seen`: 12 V, the MAC random or
// signed with a key that is not the node key.
can::CanFrame forged_next(const can::CanFrame& seen, uint32_t mac) {
    can::CanTransmitter tx;
    can::JointVoltageCmdMsg m;
    for (Q16& v : m.voltage) v = Q16::from_double(12.0);
    can::CanFrame f;
    EXPECT_TRUE(tx.encode(m, f, kFl));
    f.data[3] = static_cast<uint8_t>((f.data[3] & 0xF0u) | ((seen.data[3] + 1u) & 0x0Fu));
    for (int i = 0; i < 3; ++i) f.data[i] = static_cast<uint8_t>(mac >> (8 * i));
    return f;
}

TEST(PlantNodeFrameAuth, TheFirmwaresSignedFramesDriveTheJoints) {
    PlantNode node(5);
    SignedFirmware fw;
    uint32_t now = 0;
    for (int t = 0; t < 50; ++t) run_tick(node, fw, 3.0, now += kPeriodUs);
    EXPECT_NEAR(fl_hip(node), 3.0, 0.005 + 1e-6);
    for (int leg = 0; leg < mht::kLegCount; ++leg) {
        EXPECT_EQ(node.voltage_auth_counts(leg).accepted, 50u) << "every tick, from the first";
        EXPECT_EQ(node.voltage_auth_counts(leg).forged, 0u);
    }
}

TEST(PlantNodeFrameAuth, AForgedFrameWithTheNextCounterIsRefusedAndTheGenuineOneTaken) {
    PlantNode node(5);
    SignedFirmware fw;
    uint32_t now = 0;
    std::vector<can::CanFrame> last = settle(node, fw, 1.0, now);
    std::mt19937 rng(18);
    const security::SipHashKey operator_key = mht::hostcan::kDevelopmentKey;
    double held = 1.0;
    for (int attempt = 0; attempt < 200; ++attempt) {
        const can::CanFrame seen = fl_frame(last);
        // Random MAC; every 4th attempt a real MAC under the robot (operator) key instead of
        // the node key: another domain, refused as well.
        can::CanFrame forged = forged_next(seen, static_cast<uint32_t>(rng()));
        if (attempt % 4 == 3) {
            security::sign_frame(operator_key, security::kActuationMacDomain, 7,
                                 node.leg_verifier(kFl).last() + 1u, forged);
        }
        node.receive(forged, now + 2000);
        ASSERT_NEAR(fl_hip(node), held, 1e-3) << "attempt " << attempt << ": the forged 12 V was taken";
        held = 1.0 + 0.01 * (attempt % 2);
        last = run_tick(node, fw, held, now += kPeriodUs);
        ASSERT_NEAR(fl_hip(node), held, 1e-3) << "attempt " << attempt << ": genuine refused";
    }
    EXPECT_EQ(node.voltage_auth_counts(kFl).forged, 200u);
    EXPECT_EQ(node.voltage_auth_counts(kFl).accepted, 220u);
}

TEST(PlantNodeFrameAuth, ReplaysAreRefusedRecentAndOld) {
    PlantNode node(5);
    SignedFirmware fw;
    uint32_t now = 0;
    std::vector<std::vector<can::CanFrame>> ticks;
    for (int t = 0; t < 150; ++t) ticks.push_back(run_tick(node, fw, t % 2 ? 2.0 : -2.0, now += kPeriodUs));
    ASSERT_NEAR(fl_hip(node), 2.0, 1e-3);
    // The tick just before (-2 V), at once; then ones 1..140 ticks old.
    for (int age = 1; age < 140; ++age) {
        node.receive(fl_frame(ticks[ticks.size() - 1 - age]), now + 1000);
        ASSERT_NEAR(fl_hip(node), 2.0, 1e-3) << "a replay " << age << " ticks old was taken";
    }
    EXPECT_EQ(node.voltage_auth_counts(kFl).replayed, 15u) << "the last 16 are recognised as replays";
    EXPECT_EQ(node.voltage_auth_counts(kFl).forged, 139u - 15u) << "older ones fail the MAC";
    // The whole last tick again (its FreshnessSync included when it had one): nothing moves.
    for (const can::CanFrame& f : ticks.back()) node.receive(f, now + 2000);
    EXPECT_NEAR(fl_hip(node), 2.0, 1e-3);
    run_tick(node, fw, -1.0, now += kPeriodUs);
    EXPECT_NEAR(fl_hip(node), -1.0, 1e-3) << "the genuine next frame is still taken";
}

TEST(PlantNodeFrameAuth, OnlyBadFramesHoldTheLastGoodCommandThenZeroAfterTheTimeout) {
    PlantNode node(5);
    SignedFirmware fw;
    uint32_t now = 0;
    std::vector<can::CanFrame> last = settle(node, fw, 4.0, now);
    const uint32_t good_us = now;
    std::mt19937 rng(4);
    // The firmware's frames are all lost; the attacker's forged ones keep coming every 1 ms.
    for (uint32_t t = now + 1000; t <= good_us + 70000; t += 1000) {
        node.receive(forged_next(fl_frame(last), static_cast<uint32_t>(rng())), t);
        node.expire_voltages(t);
        if (t - good_us < PlantNode::kActuatorTimeoutUs) {
            ASSERT_NEAR(fl_hip(node), 4.0, 1e-3) << "holds the last good command at +" << t - good_us;
        } else {
            ASSERT_EQ(fl_hip(node), 0.0) << "0 V after the timeout at +" << t - good_us;
        }
    }
}

TEST(PlantNodeFrameAuth, FollowsTheFirmwareAcrossALongGapAndAReboot) {
    PlantNode node(5);
    uint32_t now = 0;
    std::vector<std::vector<can::CanFrame>> old_boot;
    {
        SignedFirmware fw(41);
        for (int t = 0; t < 30; ++t) old_boot.push_back(run_tick(node, fw, 1.5, now += kPeriodUs));
        // 35 ticks lost (more than the 4-bit freshness bridges), then frames again: taken at
        // once (the node's clock says how far the counter went).
        for (int t = 0; t < 35; ++t) fw.tick(1.5, now += kPeriodUs);
        run_tick(node, fw, 2.5, now += kPeriodUs);
        EXPECT_NEAR(fl_hip(node), 2.5, 1e-3) << "the first frame after the gap";
        // 47 ticks lost with the node's clock 150 ms off (a node that stalled): taken again by
        // the next FreshnessSync (every 10 ticks), never before it verifies.
        for (int t = 0; t < 47; ++t) fw.tick(1.5, now += kPeriodUs);
        int refused = 0;
        for (int t = 0; t < 12; ++t) {
            const std::vector<can::CanFrame> frames = fw.tick(-2.5, now += kPeriodUs);
            node.begin_tick();
            for (const can::CanFrame& f : frames) node.receive(f, now - 150000);
            refused += fl_hip(node) == -2.5 ? 0 : 1;
        }
        EXPECT_NEAR(fl_hip(node), -2.5, 1e-3);
        EXPECT_GE(refused, 1) << "the clock is off: the sync, not the clock, bridged it";
        EXPECT_LE(refused, 10) << "resynchronised within one sync period";
    }
    // The firmware reboots: a new epoch, its counter from 1 again.
    SignedFirmware rebooted(42);
    for (int t = 0; t < 3; ++t) run_tick(node, rebooted, -0.5, now += kPeriodUs);
    EXPECT_NEAR(fl_hip(node), -0.5, 1e-3) << "the new boot's frames are taken from its first tick";
    EXPECT_EQ(node.leg_verifier(kFl).epoch(), 42u);
    // The old boot's frames replayed (their counters are higher than the new boot's): refused.
    for (const auto& tick : old_boot)
        for (const can::CanFrame& f : tick) node.receive(f, now + 1000);
    EXPECT_NEAR(fl_hip(node), -0.5, 1e-3) << "a frame of the earlier boot was taken";
    EXPECT_EQ(node.leg_verifier(kFl).epoch(), 42u) << "an old FreshnessSync moved the epoch back";
}

}  // namespace
