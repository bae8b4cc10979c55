// Issue items 6 and 7 against the firmware's CAN I/O: a tag binds to its command (it names
// the command's ID; an injected frame under that ID neither drops the genuine command nor
// leaves it replayable; a held command expires after kHoldTimeoutUs), failed tags are
// throttled with a latched, reported security event, and ParamWrite/ParamSave need all 64
// bits of their MAC.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "firmware/app/can_io.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"
#include "firmware/security/command_auth.hpp"

namespace {

using namespace mht;
using namespace mht::can;
using security::SipHashKey;

constexpr SipHashKey kKey{{0x6D, 0x68, 0x74, 0x2D, 0x74, 0x65, 0x73, 0x74, 0x2D, 0x6B, 0x65, 0x79,
                           0x2D, 0x30, 0x30, 0x31}};
constexpr uint32_t kEpoch = 42;

struct Console {
    uint32_t counter = 0;
    CanTransmitter tx;
    template <class M>
    CanFrame frame(const M& m) {
        CanFrame f;
        EXPECT_TRUE(tx.encode(m, f));
        return f;
    }
    // The command and its tag frames (1 or 2), as the console puts them on the bus.
    template <class M>
    int signed_frames(const M& m, CanFrame (&out)[3]) {
        out[0] = frame(m);
        CanFrame tags[2];
        const int n = security::make_auth_tags(kKey, kEpoch, out[0], ++counter, tags);
        for (int i = 0; i < n; ++i) out[1 + i] = tags[i];
        return 1 + n;
    }
};

ModeRequestMsg request(ModeRequest r) {
    ModeRequestMsg m;
    m.mode = r;
    return m;
}

ModeRequest mode_request(CanIo& io, uint32_t now) {
    StepInputs<Q16> in;
    io.fill_inputs(in, now);
    return in.command.mode_request;
}

FirmwareAuthErrorsMsg auth_errors(CanIo& io, uint32_t now) {
    io.set_report_every_tick(true);
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames, now);
    CanReceiver monitor(kAllNodes);
    FirmwareAuthErrorsMsg m{};
    bool seen = false;
    for (int i = 0; i < n; ++i) seen = monitor.decode(frames[i], 0).read(m) || seen;
    EXPECT_TRUE(seen);
    return m;
}

TEST(CanIoTagAttack, AFrameInjectedUnderTheCommandsIdNeitherDropsItNorLeavesItReplayable) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op, attacker;
    CanFrame pair[3];
    op.signed_frames(request(ModeRequest::Posture), pair);
    // The attacker sees the genuine ModeRequest and slips its own (valid CRC) in before the tag.
    io.receive(pair[0], 1000);
    io.receive(attacker.frame(request(ModeRequest::Follow)), 1100);
    io.receive(pair[1], 1200);
    EXPECT_EQ(mode_request(io, 1200), ModeRequest::Posture);  // the genuine one, acted on
    EXPECT_EQ(io.auth_counts().forged, 0u);
    // Its counter is spent: recorded and replayed later, the pair is refused.
    io.receive(pair[0], 500000);
    io.receive(pair[1], 500100);
    EXPECT_EQ(mode_request(io, 500100), ModeRequest::None);
    EXPECT_EQ(io.auth_counts().replayed, 1u);
}

TEST(CanIoTagAttack, AFrameInjectedBetweenAParamWriteAndItsTwoTagsDropsNothing) {
    ControlStep<Q16> step(default_params<Q16>());
    CanIo io;
    io.use_posture_default(step.params().posture_default);
    io.set_auth_key(kKey, kEpoch);
    Console op, attacker;
    const int kp = find_param_field<Q16>("lf.kp_x");
    ParamWriteMsg w;
    w.param_id = static_cast<uint8_t>(kp);
    w.value = Q16::from_double(1.25);
    CanFrame frames[3];
    ASSERT_EQ(op.signed_frames(w, frames), 3);
    ParamWriteMsg junk = w;
    junk.value = Q16::from_double(2.75);
    io.receive(frames[0], 1000);
    io.receive(attacker.frame(junk), 1100);
    io.receive(frames[1], 1200);
    io.receive(frames[2], 1300);
    io.serve_params(step);
    EXPECT_NEAR(step.params().lf.kp_x.to_double(), 1.25, 1e-4);
}

TEST(CanIoTagAttack, AWrongTagAheadOfTheGenuineOneDoesNotDropTheCommand) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op;
    CanFrame pair[3];
    op.signed_frames(request(ModeRequest::Idle), pair);
    io.receive(pair[0], 1000);
    CanFrame fake = pair[1];
    fake.data[7] = static_cast<uint8_t>(fake.data[7] ^ 0x80);  // a guessed MAC
    io.receive(fake, 1050);
    io.receive(pair[1], 1100);
    EXPECT_EQ(mode_request(io, 1100), ModeRequest::Idle);
    EXPECT_EQ(io.auth_counts().forged, 1u);
}

TEST(CanIoTagAttack, ATagNamingAnotherIdAuthenticatesNothingAndAHeldCommandExpires) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op;
    CanFrame pair[3];
    op.signed_frames(request(ModeRequest::Posture), pair);
    io.receive(pair[0], 1000);
    CanFrame renamed = pair[1];
    renamed.data[0] = static_cast<uint8_t>(can_id::PostureSetpoint);  // names 0x311, not 0x300
    renamed.data[1] = static_cast<uint8_t>(can_id::PostureSetpoint >> 8);
    io.receive(renamed, 1100);
    EXPECT_EQ(io.auth_counts().orphan_tag, 1u);
    // The genuine tag, held back by the attacker past kHoldTimeoutUs: the command is gone.
    io.receive(pair[1], 1000 + security::kHoldTimeoutUs + 1);
    EXPECT_EQ(mode_request(io, 1000 + security::kHoldTimeoutUs + 1), ModeRequest::None);
    EXPECT_EQ(io.auth_counts().untagged, 1u);
    EXPECT_EQ(io.auth_counts().orphan_tag, 2u);
}

TEST(CanIoTagAttack, FailedTagsAreThrottledWithALatchedReportedAlarm) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op, attacker;
    std::mt19937 rng(3);
    // A saturated bus: a guessed tag every 115 us (one 8-byte frame at 1 Mbit/s), 10 s long.
    constexpr uint32_t kFrameUs = 115;
    constexpr uint32_t kSpanUs = 10000000;
    const CanFrame target = attacker.frame(request(ModeRequest::Follow));
    CanFrame tag = security::make_auth_tag(kKey, kEpoch, target, 1);
    uint32_t now = 0;
    for (; now < kSpanUs; now += 2 * kFrameUs) {
        io.receive(target, now);
        const auto guess = static_cast<uint32_t>(rng());
        for (int b = 0; b < 4; ++b) tag.data[4 + b] = static_cast<uint8_t>(guess >> (8 * b));
        io.receive(tag, now + kFrameUs);
    }
    const security::AuthCounts& c = io.auth_counts();
    // At most kMaxFailures MACs tried per lockout cycle (window, then lockout): ~8 guesses/s.
    const uint32_t cycles = kSpanUs / security::kLockoutUs + 1;
    EXPECT_LE(c.forged, security::kMaxFailures * cycles);
    EXPECT_GE(c.throttled, 40000u);  // the rest of ~43 000 tags refused unverified
    EXPECT_EQ(c.accepted, 0u);
    FirmwareAuthErrorsMsg e = auth_errors(io, now);
    EXPECT_TRUE(e.alarm);
    EXPECT_TRUE(e.locked);
    // While locked even the genuine console is refused; once the lockout is over it is taken,
    // and the alarm stays latched for the operator to see.
    CanFrame pair[3];
    op.signed_frames(request(ModeRequest::Idle), pair);
    for (int i = 0; i < 2; ++i) io.receive(pair[i], now);
    EXPECT_EQ(mode_request(io, now), ModeRequest::None);
    const uint32_t later = now + security::kLockoutUs + 1;
    op.signed_frames(request(ModeRequest::Idle), pair);
    for (int i = 0; i < 2; ++i) io.receive(pair[i], later);
    EXPECT_EQ(mode_request(io, later), ModeRequest::Idle);
    e = auth_errors(io, later);
    EXPECT_TRUE(e.alarm);
    EXPECT_FALSE(e.locked);
}

TEST(CanIoTagAttack, ParamWriteNeedsAll64MacBits) {
    ControlStep<Q16> step(default_params<Q16>());
    CanIo io;
    io.use_posture_default(step.params().posture_default);
    io.set_auth_key(kKey, kEpoch);
    Console op;
    const int kp = find_param_field<Q16>("lf.kp_x");
    ASSERT_GE(kp, 0);
    const double before = step.params().lf.kp_x.to_double();
    ParamWriteMsg w;
    w.param_id = static_cast<uint8_t>(kp);
    w.value = Q16::from_double(2.5);
    CanFrame frames[3];
    ASSERT_EQ(op.signed_frames(w, frames), 3);  // command, AuthTag, AuthTagExt
    // Low 32 bits right, no extension: not applied.
    io.receive(frames[0], 1000);
    io.receive(frames[1], 1010);
    io.serve_params(step);
    EXPECT_DOUBLE_EQ(step.params().lf.kp_x.to_double(), before);
    // Low half right, high half wrong: forged.
    op.signed_frames(w, frames);
    CanFrame wrong_high = frames[2];
    wrong_high.data[4] = static_cast<uint8_t>(wrong_high.data[4] ^ 1);
    io.receive(frames[0], 20000);
    io.receive(frames[1], 20010);
    io.receive(wrong_high, 20020);
    io.serve_params(step);
    EXPECT_DOUBLE_EQ(step.params().lf.kp_x.to_double(), before);
    EXPECT_EQ(io.auth_counts().forged, 1u);
    // All of it: applied.
    op.signed_frames(w, frames);
    for (int i = 0; i < 3; ++i) io.receive(frames[i], 40000 + 10 * static_cast<uint32_t>(i));
    io.serve_params(step);
    EXPECT_NEAR(step.params().lf.kp_x.to_double(), 2.5, 1e-4);
    // An AuthTag injected between the genuine AuthTag and its AuthTagExt drops nothing.
    w.value = Q16::from_double(2.0);
    op.signed_frames(w, frames);
    CanFrame injected = frames[1];
    injected.data[5] = static_cast<uint8_t>(injected.data[5] ^ 0x10);
    io.receive(frames[0], 60000);
    io.receive(frames[1], 60010);
    io.receive(injected, 60015);
    io.receive(frames[2], 60020);
    io.serve_params(step);
    EXPECT_NEAR(step.params().lf.kp_x.to_double(), 2.0, 1e-4);
}

}  // namespace
