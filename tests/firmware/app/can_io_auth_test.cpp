// Authenticated operator commands wired into the firmware's CAN I/O (firmware/app/can_io.hpp):
// only commands whose AuthTag verifies are acted on; forged, replayed, stale and untagged ones
// are refused, counted and reported in FirmwareAuthErrors; ESTOP needs no tag; an
// unprovisioned robot refuses every authenticated command; key provisioning over CAN into the
// (emulated) flash and the boot sequence (boot_command_auth) that keys the gate per epoch.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "firmware/app/can_io.hpp"
#include "firmware/app/command_auth_boot.hpp"
#include "firmware/params/param_fields.hpp"
#include "firmware/params/params.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace {

using namespace mht;
using namespace mht::can;
using security::SipHashKey;

constexpr SipHashKey kKey{{0x6D, 0x68, 0x74, 0x2D, 0x74, 0x65, 0x73, 0x74, 0x2D, 0x6B, 0x65, 0x79,
                           0x2D, 0x30, 0x30, 0x31}};
constexpr SipHashKey kOtherKey{{0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0A, 0x0B,
                                0x0C, 0x0D, 0x0E, 0x0F, 0x10}};
constexpr uint32_t kEpoch = 42;

// The operator console: frames through the firmware's encoder, each command with its tag.
struct Console {
    SipHashKey key = kKey;
    uint32_t epoch = kEpoch;
    uint32_t counter = 0;
    CanTransmitter tx;
    CanFrame last_command{}, last_tag{};

    template <class M>
    CanFrame frame(const M& m) {
        CanFrame f;
        EXPECT_TRUE(tx.encode(m, f));
        return f;
    }
    template <class M>
    void command(CanIo& io, const M& m, uint32_t now, uint32_t counter_step = 1) {
        last_command = frame(m);
        counter += counter_step;
        last_tag = security::make_auth_tag(key, epoch, last_command, counter);
        io.receive(last_command, now);
        io.receive(last_tag, now);
    }
};

ModeRequestMsg request(ModeRequest r) {
    ModeRequestMsg m;
    m.mode = r;
    return m;
}

struct Reports {
    FirmwareAuthErrorsMsg errors{};
    FirmwareAuthSessionMsg session{};
    bool seen_errors = false, seen_session = false;
};

Reports reports(CanIo& io) {
    io.set_report_every_tick(true);
    CanFrame frames[CanIo::kMaxTxFrames];
    const int n = io.make_frames(StepOutputs<Q16>{}, 0, frames, CanIo::kMaxTxFrames);
    CanReceiver monitor(kAllNodes);
    Reports r;
    for (int i = 0; i < n; ++i) {
        const RxResult d = monitor.decode(frames[i], 0);
        EXPECT_TRUE(d.accepted()) << frames[i].id;
        r.seen_errors = d.read(r.errors) || r.seen_errors;
        r.seen_session = d.read(r.session) || r.seen_session;
    }
    EXPECT_TRUE(r.seen_errors && r.seen_session);
    return r;
}

TEST(CanIoAuth, AValidTagReleasesTheCommandAndTheSessionIsReported) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op;
    StepInputs<Q16> in;
    op.command(io, request(ModeRequest::Follow), 1000);
    io.fill_inputs(in, 1000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::Follow);
    const Reports r = reports(io);
    EXPECT_EQ(r.errors.state, AuthState::Ready);
    EXPECT_EQ(r.session.epoch, kEpoch);
    EXPECT_EQ(r.session.last_counter, 1u);
    EXPECT_EQ(io.auth_counts().accepted, 1u);
}

TEST(CanIoAuth, ForgedReplayedStaleAndUntaggedCommandsAreRefusedCountedAndNeverActedOn) {
    ControlStep<Q16> step(default_params<Q16>());
    CanIo io;
    io.use_posture_default(step.params().posture_default);
    io.set_auth_key(kKey, kEpoch);
    Console op;
    Console forger;
    forger.key = kOtherKey;
    StepInputs<Q16> in;

    // Forged: the right frame with a tag under another key.
    forger.command(io, request(ModeRequest::Follow), 0);
    io.fill_inputs(in, 0);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);
    // Forged: a genuine tag on an altered frame (another mode, CRC recomputed by the encoder).
    op.command(io, request(ModeRequest::Posture), 10000);
    const CanFrame genuine_tag = op.last_tag;
    io.fill_inputs(in, 10000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::Posture);
    const CanFrame altered = forger.frame(request(ModeRequest::Follow));
    io.receive(altered, 20000);
    io.receive(genuine_tag, 20000);
    io.fill_inputs(in, 20000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);

    // Replayed: the genuine pair again, byte for byte.
    io.receive(op.last_command, 30000);
    io.receive(op.last_tag, 30000);
    io.fill_inputs(in, 30000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);

    // Stale: a counter far ahead of the last accepted.
    op.command(io, request(ModeRequest::Follow), 40000, security::kFreshnessWindow + 1);
    io.fill_inputs(in, 40000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);

    // A parameter write with a forged tag changes nothing and is not answered.
    const int kp = find_param_field<Q16>("lf.kp_x");
    ASSERT_GE(kp, 0);
    const double kp_before = step.params().lf.kp_x.to_double();
    ParamWriteMsg w;
    w.param_id = static_cast<uint8_t>(kp);
    w.value = Q16::from_double(7.5);
    forger.command(io, w, 50000);
    io.serve_params(step);  // between ticks: nothing was queued
    EXPECT_DOUBLE_EQ(step.params().lf.kp_x.to_double(), kp_before);

    // Untagged: a command replaced by the next before its tag; the next one is released.
    io.receive(op.frame(request(ModeRequest::Idle)), 60000);
    op.counter = 1;  // the stale frame's counter was never accepted: resume after 1
    op.command(io, request(ModeRequest::Posture), 60000);
    io.fill_inputs(in, 60000);
    // ... but the stale and the untagged frame used up two of this console's E2E alive
    // counters: the released one is a skip to the decoder (rejected, resynchronised), as after
    // any two lost frames; the console's next one is taken.
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);
    EXPECT_EQ(io.rx_errors().get(RxStatus::SkippedCounter), 1u);
    op.command(io, request(ModeRequest::Posture), 65000);
    io.fill_inputs(in, 65000);
    EXPECT_EQ(in.command.mode_request, ModeRequest::Posture);

    // An orphan tag and a short tag.
    io.receive(op.last_tag, 70000);
    CanFrame short_tag = op.last_tag;
    short_tag.dlc = 4;
    io.receive(short_tag, 70000);

    const security::AuthCounts& c = io.auth_counts();
    EXPECT_EQ(c.forged, 3u);
    EXPECT_EQ(c.replayed, 1u);
    EXPECT_EQ(c.stale, 1u);
    EXPECT_EQ(c.untagged, 1u);
    EXPECT_EQ(c.orphan_tag, 1u);
    EXPECT_EQ(c.malformed_tag, 1u);
    EXPECT_EQ(c.accepted, 3u);
    const Reports r = reports(io);
    EXPECT_EQ(r.errors.state, AuthState::Ready);
    EXPECT_EQ(r.errors.forged, 3u);
    EXPECT_EQ(r.errors.replayed, 1u);
    EXPECT_EQ(r.errors.stale, 1u);
    EXPECT_EQ(r.errors.untagged, 1u);
    EXPECT_EQ(r.errors.bad_tag, 2u);
    EXPECT_EQ(r.errors.no_key, 0u);
    EXPECT_EQ(r.session.last_counter, 3u);
    // The refused frames never reached the decoder: no E2E rejection but that one skip.
    EXPECT_EQ(io.rx_errors().total(), 1u);
}

TEST(CanIoAuth, OnlyAuthenticatedSetpointsAndHeartbeatsFeedTheWatchdog) {
    CanIo io;
    io.set_auth_key(kKey, kEpoch);
    Console op;
    Console forger;
    forger.key = kOtherKey;
    StepInputs<Q16> in;
    op.command(io, OperatorHeartbeatMsg{}, 1000);
    for (uint32_t t = 100000; t <= 600000; t += 100000) {
        forger.command(io, OperatorHeartbeatMsg{}, t);
        FormationSetpointMsg f;
        f.range = Q16::from_double(3.0);
        forger.command(io, f, t);
        io.receive(forger.frame(OperatorHeartbeatMsg{}), t);  // no tag at all
    }
    io.fill_inputs(in, 600000);
    EXPECT_EQ(in.command_age_us, 599000u);  // still the one genuine heartbeat at 1 ms
    EXPECT_NEAR(in.command.range_d.to_double(), 1.0, 1e-6);  // the default, not the forged 3 m
    op.command(io, OperatorHeartbeatMsg{}, 600000);
    io.fill_inputs(in, 600000);
    EXPECT_EQ(in.command_age_us, 0u);
}

TEST(CanIoAuth, EstopNeedsNoTagNoKeyAndStopsWhileACommandWaitsForItsTag) {
    for (bool provisioned : {false, true}) {
        CanIo io;
        if (provisioned) io.set_auth_key(kKey, kEpoch);
        Console op;
        StepInputs<Q16> in;
        io.receive(op.frame(request(ModeRequest::Follow)), 0);  // held, tag never comes
        io.receive(op.frame(EstopMsg{}), 0);
        io.fill_inputs(in, 0);
        EXPECT_TRUE(in.command.estop) << provisioned;
        EXPECT_EQ(io.auth_counts().estop, 1u);
        // Leaving ESTOP needs an authenticated Reset: a forged one leaves it latched.
        Console forger;
        forger.key = kOtherKey;
        forger.command(io, request(ModeRequest::Reset), 10000);
        io.fill_inputs(in, 10000);
        EXPECT_TRUE(in.command.estop);
        if (provisioned) {
            op.command(io, request(ModeRequest::Reset), 20000);
            io.fill_inputs(in, 20000);
            EXPECT_FALSE(in.command.estop);
        }
    }
}

TEST(CanIoAuth, AnUnprovisionedRobotRefusesEveryAuthenticatedCommandAndSaysSo) {
    CanIo io;  // no set_auth_key(): never provisioned
    Console op;
    StepInputs<Q16> in;
    op.command(io, request(ModeRequest::Posture), 0);
    op.command(io, OperatorHeartbeatMsg{}, 0);
    io.fill_inputs(in, 0);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);
    EXPECT_EQ(in.command_age_us, UINT32_MAX);
    const Reports r = reports(io);
    EXPECT_EQ(r.errors.state, AuthState::NoKey);
    EXPECT_EQ(r.errors.no_key, 2u);
    EXPECT_EQ(r.session.epoch, 0u);
    // ParamRead is not authenticated (it moves nothing): the console can still read.
    ParamReadMsg read;
    read.param_id = 0;
    EXPECT_EQ(io.receive(op.frame(read), 0), RxStatus::Accepted);
}

TEST(CanIoAuth, AKeyWithoutACommittedEpochAuthenticatesNothing) {
    CanIo io;
    io.set_auth_key(kKey, 0);
    Console op;
    op.epoch = 0;
    StepInputs<Q16> in;
    op.command(io, request(ModeRequest::Posture), 0);
    io.fill_inputs(in, 0);
    EXPECT_EQ(in.command.mode_request, ModeRequest::None);
    EXPECT_EQ(reports(io).errors.state, AuthState::NoEpoch);
}

// Flash layout of these tests: key sector 0, epoch banks 1 and 2.
class CanIoProvisioning : public ::testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_can_io_auth_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
        emu_ = std::make_unique<sim::FlashEmulator>(path_, 3);
    }
    void TearDown() override {
        emu_.reset();
        std::remove(path_.c_str());
    }
    CommandAuthStore store() { return {emu_->device(), 0, {1, 2}}; }
    static void provision(CanIo& io, const SipHashKey& key, uint32_t now) {
        CanFrame frames[3];
        security::KeyProvisioning::make_frames(key, frames);
        for (const CanFrame& f : frames) io.receive(f, now);
    }
    std::string path_;
    std::unique_ptr<sim::FlashEmulator> emu_;
};

TEST_F(CanIoProvisioning, OverCanAtFirstBootThenEveryBootLoadsItWithANewEpoch) {
    StepInputs<Q16> in;
    uint32_t first_epoch = 0;
    CanFrame recorded_command{}, recorded_tag{};
    {
        CanIo io;
        const CommandAuthBoot boot = boot_command_auth(io, store(), {});
        EXPECT_EQ(boot.key, security::KeyStatus::Absent);
        ASSERT_TRUE(boot.epoch.ok());
        first_epoch = boot.epoch.epoch;
        EXPECT_EQ(io.auth_state(), AuthState::NoKey);
        Console op;
        op.epoch = first_epoch;
        op.command(io, request(ModeRequest::Posture), 0);
        io.fill_inputs(in, 0);
        EXPECT_EQ(in.command.mode_request, ModeRequest::None);  // refused: no key yet

        // A garbled sequence (one key byte flipped in part 1) fails its fingerprint.
        CanFrame frames[3];
        security::KeyProvisioning::make_frames(kKey, frames);
        frames[1].data[3] ^= 0x40;
        for (const CanFrame& f : frames) io.receive(f, 0);
        EXPECT_EQ(io.auth_state(), AuthState::NoKey);

        provision(io, kKey, 1000);
        EXPECT_EQ(io.auth_state(), AuthState::Ready);
        op.command(io, request(ModeRequest::Posture), 2000);
        io.fill_inputs(in, 2000);
        EXPECT_EQ(in.command.mode_request, ModeRequest::Posture);
        recorded_command = op.last_command;
        recorded_tag = op.last_tag;
        // A second provisioning without the strap cannot replace the key.
        provision(io, kOtherKey, 3000);
        Console other;
        other.key = kOtherKey;
        other.epoch = first_epoch;
        other.counter = op.counter;
        other.command(io, request(ModeRequest::Follow), 4000);
        io.fill_inputs(in, 4000);
        EXPECT_EQ(in.command.mode_request, ModeRequest::None);
    }
    {  // Reboot: the key comes from flash, the epoch is new, the old boot's frames fail.
        CanIo io;
        const CommandAuthBoot boot = boot_command_auth(io, store(), {});
        EXPECT_EQ(boot.key, security::KeyStatus::Present);
        ASSERT_TRUE(boot.epoch.ok());
        EXPECT_GT(boot.epoch.epoch, first_epoch);
        EXPECT_EQ(io.auth_state(), AuthState::Ready);
        io.receive(recorded_command, 0);
        io.receive(recorded_tag, 0);
        io.fill_inputs(in, 0);
        EXPECT_EQ(in.command.mode_request, ModeRequest::None);
        EXPECT_EQ(io.auth_counts().forged, 1u);
        Console op;
        op.epoch = boot.epoch.epoch;
        op.command(io, request(ModeRequest::Follow), 10000);
        io.fill_inputs(in, 10000);
        EXPECT_EQ(in.command.mode_request, ModeRequest::Follow);
    }
    {  // Rotation: with the PROVISION strap set at reset a new key replaces the old one.
        CanIo io;
        const CommandAuthBoot boot = boot_command_auth(io, store(), {true});
        provision(io, kOtherKey, 0);
        Console op;
        op.epoch = boot.epoch.epoch;
        op.command(io, request(ModeRequest::Follow), 1000);
        io.fill_inputs(in, 1000);
        EXPECT_EQ(in.command.mode_request, ModeRequest::None);  // the old key no longer works
        Console other;
        other.key = kOtherKey;
        other.epoch = boot.epoch.epoch;
        other.counter = 1;
        other.command(io, request(ModeRequest::Follow), 2000);
        io.fill_inputs(in, 2000);
        EXPECT_EQ(in.command.mode_request, ModeRequest::Follow);
    }
}

}  // namespace
