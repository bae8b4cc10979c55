// Issue item 5: FirmwareAuthSession is authenticated (FirmwareAuthSessionTag, its own MAC
// domain "S", over the console's AuthChallenge nonce). Before, a console took epoch and
// counter from any 0x403 frame: a forged session made it sign for the next, predictable boot
// epoch (recorded, replayed after the reboot), or pushed its counter past the firmware's
// window for good. Here a CommandSigner against the firmware's own CanIo, and an attacker.
#include <gtest/gtest.h>

#include <cstdint>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/session_mac.hpp"
#include "host_sim/can/command_signer.hpp"

namespace {

using namespace mht;
using namespace mht::can;

constexpr security::SipHashKey kKey{{9, 8, 7, 6, 5, 4, 3, 2, 1, 0, 11, 12, 13, 14, 15, 16}};
constexpr uint32_t kEpoch = 1000;

uint64_t mac_of(const FirmwareAuthSessionTagMsg& t) {
    return (uint64_t{static_cast<uint32_t>(t.mac[1])} << 32) | static_cast<uint32_t>(t.mac[0]);
}

// The firmware's answer to whatever it last received, fed to the signer as a console would.
void deliver_session(CanIo& io, hostcan::CommandSigner& signer, uint32_t now) {
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames, now);
    CanReceiver console(node_bit(Node::OPERATOR));
    for (int i = 0; i < n; ++i) {
        const RxResult r = console.decode(frames[i], now);
        FirmwareAuthSessionMsg s;
        FirmwareAuthSessionTagMsg t;
        if (r.read(s)) signer.on_session(s.epoch, s.last_counter);
        if (r.read(t)) signer.on_session_tag(mac_of(t));
    }
}

// A forged session: the attacker's epoch and counter, with a tag it made up.
void forged_session(hostcan::CommandSigner& signer, uint32_t epoch, uint32_t last_counter) {
    signer.on_session(epoch, last_counter);
    signer.on_session_tag(0x0123456789ABCDEFull);
}

bool accepted(CanIo& io, hostcan::CommandSigner& signer, uint32_t now) {
    CanTransmitter tx;  // a fresh E2E sender: the first frame after 1 s is always in step
    CanFrame cmd;
    ModeRequestMsg m;
    m.mode = ModeRequest::Idle;
    tx.encode(m, cmd);
    CanFrame tags[2];
    const int n = signer.tags(cmd, tags);
    const uint32_t before = io.auth_counts().accepted;
    io.receive(cmd, now);
    for (int i = 0; i < n; ++i) io.receive(tags[i], now);
    return io.auth_counts().accepted == before + 1;
}

TEST(CommandSignerSession, OnlyASessionTaggedOverTheConsolesNonceIsTrusted) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    hostcan::CommandSigner signer(kKey);
    forged_session(signer, kEpoch + 1, 0);  // before any genuine one
    EXPECT_FALSE(signer.ready());
    io.receive(signer.challenge(), 0);
    deliver_session(io, signer, 0);
    ASSERT_TRUE(signer.ready());
    EXPECT_EQ(signer.epoch(), kEpoch);
    EXPECT_TRUE(accepted(io, signer, 2000000));
}

TEST(CommandSignerSession, AForgedNextEpochIsNeverSignedFor) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    hostcan::CommandSigner signer(kKey);
    io.receive(signer.challenge(), 0);
    deliver_session(io, signer, 0);
    forged_session(signer, kEpoch + 1, 0);
    EXPECT_EQ(signer.epoch(), kEpoch);
    EXPECT_TRUE(signer.wants_challenge());  // it asks the firmware instead
    // What it signs now is refused by the firmware after its reboot into kEpoch + 1.
    CanTransmitter tx;
    CanFrame cmd;
    tx.encode(ModeRequestMsg{}, cmd);
    CanFrame tags[2];
    signer.tags(cmd, tags);
    security::CommandAuthenticator rebooted(kKey, kEpoch + 1);
    CanFrame out{};
    rebooted.on_frame(cmd, out, 0);
    EXPECT_EQ(rebooted.on_frame(tags[0], out, 0), security::GateResult::Rejected);
    EXPECT_EQ(rebooted.counts().forged, 1u);
}

TEST(CommandSignerSession, AForgedCounterCannotPushTheConsoleOutOfTheWindow) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    hostcan::CommandSigner signer(kKey);
    io.receive(signer.challenge(), 0);
    deliver_session(io, signer, 0);
    uint32_t now = 2000000;
    for (int round = 0; round < 20; ++round) {
        forged_session(signer, kEpoch, signer.next_counter() + security::kFreshnessWindow);
        forged_session(signer, kEpoch, 0x7FFFFFF0u);
        EXPECT_TRUE(accepted(io, signer, now)) << round;
        now += 2000000;
    }
    EXPECT_LT(signer.next_counter(), 30u);
}

TEST(CommandSignerSession, ARecordedSessionOfAnEarlierChallengeDoesNotVerify) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    hostcan::CommandSigner signer(kKey);
    io.receive(signer.challenge(), 0);
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames, 0);
    // The attacker recorded that answer; the console challenges again and is fed the old one.
    hostcan::CommandSigner later(kKey);
    io.receive(later.challenge(), 10000);
    CanReceiver console(node_bit(Node::OPERATOR));
    for (int i = 0; i < n; ++i) {
        const RxResult r = console.decode(frames[i], 0);
        FirmwareAuthSessionMsg s;
        FirmwareAuthSessionTagMsg t;
        if (r.read(s)) later.on_session(s.epoch, s.last_counter);
        if (r.read(t)) later.on_session_tag(mac_of(t));
    }
    EXPECT_FALSE(later.ready());
    deliver_session(io, later, 10000);
    EXPECT_TRUE(later.ready());
}

}  // namespace
