// Issue 18 item 4, the firmware: LeaderMeasurement carries a 24-bit MAC and a 4-bit freshness
// (firmware/security/leader_auth.hpp) and is checked before the decoder (frame_auth.hpp). A
// forged frame (no key, the wrong key, the robot key in place of the node key, an altered
// byte) or a replayed one never reaches the step's inputs - the follower's leader - and is
// counted in FirmwareFrameAuth; the vision node's genuine frames, freshness from
// FreshnessSync, are all taken.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/frame_mac.hpp"
#include "firmware/security/leader_auth.hpp"

namespace {

using namespace mht;
using namespace mht::can;

constexpr security::SipHashKey kKey{{0x10, 0x32, 0x54, 0x76, 0x98, 0xBA, 0xDC, 0xFE, 0x01, 0x23,
                                     0x45, 0x67, 0x89, 0xAB, 0xCD, 0xEF}};
constexpr uint32_t kEpoch = 7;

LeaderMeasurementMsg at(double range) {
    LeaderMeasurementMsg m;
    m.range = Q16::from_double(range);
    m.bearing = Q16::from_double(0.1);
    m.quality = 12;
    return m;
}

CanFrame signed_leader(const LeaderMeasurementMsg& m, uint32_t freshness,
                       const security::SipHashKey& node_key = security::derive_node_key(kKey)) {
    CanTransmitter tx;
    CanFrame f;
    EXPECT_TRUE(tx.encode(m, f));
    security::sign_frame(node_key, security::kLeaderMacDomain, kEpoch, freshness, f);
    return f;
}

StepInputs<Q16> inputs(CanIo& io, uint32_t now) {
    StepInputs<Q16> in;
    io.fill_inputs(in, now);
    return in;
}

FirmwareFrameAuthMsg report(CanIo& io) {
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames, 0);
    CanReceiver rx(kAllNodes);
    FirmwareFrameAuthMsg m;
    for (int i = 0; i < n; ++i)
        if (rx.decode(frames[i], 0).read(m)) return m;
    ADD_FAILURE() << "no FirmwareFrameAuth";
    return m;
}

TEST(CanIoLeaderAuth, AForgedLeaderMeasurementNeverReachesTheFollower) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    std::mt19937 rng(4);
    // Forged before any genuine frame: random MACs over every freshness nibble.
    for (uint32_t i = 0; i < 64; ++i) {
        CanFrame f = signed_leader(at(0.5), i);
        for (int b = 0; b < 3; ++b) f.data[b] = static_cast<uint8_t>(rng());
        io.receive(f, 1000);
    }
    EXPECT_FALSE(inputs(io, 2000).leader.present) << "a forged measurement reached the step";
    // The genuine one, then forgeries of a far leader: the wrong key, the robot key (another
    // domain), a byte altered after signing.
    io.receive(signed_leader(at(2.0), 1), 3000);
    StepInputs<Q16> in = inputs(io, 3000);
    ASSERT_TRUE(in.leader.present);
    EXPECT_NEAR(in.leader.value.range.to_double(), 2.0, 0.002 + 1e-5);
    const uint32_t sequence = in.leader.value.sequence;
    security::SipHashKey other = kKey;
    other.bytes[0] ^= 1;
    io.receive(signed_leader(at(30.0), 2, security::derive_node_key(other)), 4000);
    io.receive(signed_leader(at(30.0), 3, kKey), 4000);
    CanFrame altered = signed_leader(at(2.0), 4);
    altered.data[5] ^= 0x10;  // range bits
    io.receive(altered, 4000);
    // Replays of the genuine frame: at once and later.
    io.receive(signed_leader(at(2.0), 1), 5000);
    io.receive(signed_leader(at(2.0), 1), 9000);
    in = inputs(io, 9000);
    EXPECT_NEAR(in.leader.value.range.to_double(), 2.0, 0.002 + 1e-5) << "a forged range reached the step";
    EXPECT_EQ(in.leader.value.sequence, sequence) << "a refused frame counted as a new image";
    const security::FrameAuthCounts& c = io.leader_auth_counts();
    EXPECT_EQ(c.accepted, 1u);
    EXPECT_EQ(c.forged, 64u + 3u);
    EXPECT_EQ(c.replayed, 2u);
    const FirmwareFrameAuthMsg r = report(io);
    EXPECT_TRUE(r.signing);
    EXPECT_EQ(r.leader_forged, 67);
    EXPECT_EQ(r.leader_replayed, 2);
    EXPECT_EQ(r.leader_accepted, 1);
    // The next genuine frame is still taken.
    io.receive(signed_leader(at(2.1), 5), 10000);
    EXPECT_NEAR(inputs(io, 10000).leader.value.range.to_double(), 2.1, 0.002 + 1e-5);
}

TEST(CanIoLeaderAuth, WithoutAKeyEveryLeaderMeasurementIsRefused) {
    CanIo io;
    io.receive(signed_leader(at(2.0), 1), 1000);
    EXPECT_FALSE(inputs(io, 1000).leader.present);
    EXPECT_EQ(io.leader_auth_counts().no_key, 1u);
    EXPECT_FALSE(report(io).signing);
}

// The vision node's freshness (LeaderSigner: one more than the newest counter it verified in
// FreshnessSync and JointVoltageCmd_FL) against the firmware's own counter, tick by tick over
// 60 s with a camera image every 3 or 4 ticks, and the firmware's frames of one tick in 7
// lost to the vision node: every frame accepted, every one a new image.
TEST(CanIoLeaderAuth, TheVisionNodesFramesAreAllTakenOverAMinute) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    security::LeaderSigner vision;
    vision.set_robot_key(kKey);
    vision.on_epoch_hint(kEpoch);
    CanTransmitter tx;
    int sent = 0;
    uint32_t last_sequence = 0;
    for (uint32_t tick = 1; tick <= 6000; ++tick) {
        const uint32_t now = tick * 10000u;
        if (tick % 10 == 3 || tick % 10 == 6 || tick % 10 == 0) {  // 30 images a second
            CanFrame f;
            ASSERT_TRUE(tx.encode(at(1.0 + 1e-4 * tick), f));
            if (vision.sign(f)) {
                io.receive(f, now);
                ++sent;
                const StepInputs<Q16> in = inputs(io, now);
                ASSERT_TRUE(in.leader.present);
                if (sent > 1) ASSERT_EQ(in.leader.value.sequence, last_sequence + 1u) << "tick " << tick;
                last_sequence = in.leader.value.sequence;
            }
        }
        CanFrame frames[CanIo::kMaxTxFrames];
        const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames, now);
        if (tick % 7 == 4) continue;  // lost on the way to the vision node
        for (int i = 0; i < n; ++i) vision.on_frame(frames[i]);
    }
    EXPECT_GE(sent, 1790);
    EXPECT_EQ(io.leader_auth_counts().accepted, static_cast<uint32_t>(sent));
    EXPECT_EQ(io.leader_auth_counts().forged + io.leader_auth_counts().replayed, 0u);
}

}  // namespace
