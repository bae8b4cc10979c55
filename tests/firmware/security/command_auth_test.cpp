// Authenticated operator commands: the tag layout against libsodium, forged / replayed / stale
// rejection and counting, ESTOP without a key, and key provisioning in flash.
#include <gtest/gtest.h>
#include <sodium.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "firmware/security/command_auth.hpp"
#include "firmware/security/command_mac.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/security/key_record.hpp"
#include "firmware/params/param_store.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::security {
namespace {

using can::CanFrame;

constexpr uint32_t kEpoch = 7;

SipHashKey key_from(uint64_t seed) {
    std::mt19937_64 rng(seed);
    SipHashKey k{};
    for (auto& b : k.bytes) b = static_cast<uint8_t>(rng());
    return k;
}

CanFrame posture_setpoint(uint8_t salt) {
    CanFrame f;
    f.id = 0x311;
    f.dlc = 8;
    for (uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(salt * 31 + i);
    return f;
}

bool same_frame(const CanFrame& a, const CanFrame& b) {
    if (a.id != b.id || a.dlc != b.dlc) return false;
    for (int i = 0; i < a.dlc; ++i) {
        if (a.data[i] != b.data[i]) return false;
    }
    return true;
}

// The tag a console computes, built from the documented byte layout with libsodium.
uint32_t libsodium_tag(const SipHashKey& key, uint32_t epoch, const CanFrame& f, uint32_t counter) {
    std::vector<uint8_t> m = {'M'};
    for (int i = 0; i < 4; ++i) m.push_back(static_cast<uint8_t>(epoch >> (8 * i)));
    m.push_back(static_cast<uint8_t>(f.id));
    m.push_back(static_cast<uint8_t>(f.id >> 8));
    m.push_back(f.dlc);
    for (int i = 0; i < f.dlc; ++i) m.push_back(f.data[i]);
    for (int i = 0; i < 4; ++i) m.push_back(static_cast<uint8_t>(counter >> (8 * i)));
    uint8_t out[crypto_shorthash_BYTES];
    crypto_shorthash(out, m.data(), m.size(), key.bytes);
    return uint32_t{out[0]} | (uint32_t{out[1]} << 8) | (uint32_t{out[2]} << 16) | (uint32_t{out[3]} << 24);
}

uint32_t tag_mac(const CanFrame& tag) {
    return uint32_t{tag.data[4]} | (uint32_t{tag.data[5]} << 8) | (uint32_t{tag.data[6]} << 16) |
           (uint32_t{tag.data[7]} << 24);
}

TEST(CommandMac, TagFrameMatchesTheDocumentedLayoutComputedWithLibsodium) {
    ASSERT_GE(sodium_init(), 0);
    std::mt19937_64 rng(99);
    for (int run = 0; run < 5000; ++run) {
        const SipHashKey key = key_from(rng());
        CanFrame f;
        f.id = static_cast<uint32_t>(rng() % 0x800);
        f.dlc = static_cast<uint8_t>(rng() % 9);
        for (auto& b : f.data) b = static_cast<uint8_t>(rng());
        const auto counter = static_cast<uint32_t>(rng());
        const auto epoch = static_cast<uint32_t>(rng());
        const CanFrame tag = make_auth_tag(key, epoch, f, counter);
        ASSERT_EQ(tag.id, kAuthTagId);
        ASSERT_EQ(tag.dlc, 8);
        ASSERT_EQ(uint32_t{tag.data[0]} | (uint32_t{tag.data[1]} << 8) | (uint32_t{tag.data[2]} << 16) |
                      (uint32_t{tag.data[3]} << 24),
                  counter);
        ASSERT_EQ(tag_mac(tag), libsodium_tag(key, epoch, f, counter)) << run;
    }
}

class Gate : public testing::Test {
protected:
    SipHashKey key_ = key_from(1);
    CommandAuthenticator auth_{key_, kEpoch};
    uint32_t counter_ = 0;

    GateResult send(const CanFrame& command, uint32_t counter, CanFrame* released = nullptr) {
        CanFrame out{};
        EXPECT_EQ(auth_.on_frame(command, out), GateResult::Held);
        const GateResult r = auth_.on_frame(make_auth_tag(key_, kEpoch, command, counter), out);
        if (released != nullptr) *released = out;
        return r;
    }
};

TEST_F(Gate, GenuineCommandsAreReleasedUnchanged) {
    for (uint8_t i = 1; i <= 50; ++i) {
        CanFrame out{};
        const CanFrame cmd = posture_setpoint(i);
        ASSERT_EQ(send(cmd, ++counter_, &out), GateResult::Released);
        EXPECT_TRUE(same_frame(out, cmd));
    }
    EXPECT_EQ(auth_.counts().accepted, 50u);
    EXPECT_EQ(auth_.last_counter(), 50u);
}

TEST_F(Gate, ForgedTagsAreRejectedAndCounted) {
    const CanFrame cmd = posture_setpoint(3);
    std::mt19937 rng(5);
    constexpr int kGuesses = 20000;
    for (int i = 0; i < kGuesses; ++i) {
        CanFrame out{};
        auth_.on_frame(cmd, out);
        CanFrame tag = make_auth_tag(key_, kEpoch, cmd, 1);
        const auto guess = static_cast<uint32_t>(rng());
        if (guess == tag_mac(tag)) continue;  // (a right guess is not a forgery)
        for (int b = 0; b < 4; ++b) tag.data[4 + b] = static_cast<uint8_t>(guess >> (8 * b));
        ASSERT_EQ(auth_.on_frame(tag, out), GateResult::Rejected);
    }
    EXPECT_EQ(auth_.counts().forged, static_cast<uint32_t>(kGuesses));
    EXPECT_EQ(auth_.counts().accepted, 0u);
    EXPECT_EQ(auth_.last_counter(), 0u);  // a forgery does not move the counter
}

TEST_F(Gate, ATagDoesNotCarryOverToAnyOtherContent) {
    const CanFrame cmd = posture_setpoint(9);
    const uint32_t good = command_mac(key_, {kEpoch, cmd.id, cmd.dlc, cmd.data, 1});
    int forged = 0;
    for (int bit = 0; bit < 64; ++bit) {  // every data bit
        CanFrame f = cmd;
        f.data[bit / 8] = static_cast<uint8_t>(f.data[bit / 8] ^ (1u << (bit % 8)));
        EXPECT_EQ(auth_.verify(f, 1, good), AuthVerdict::Forged);
        ++forged;
    }
    CanFrame other_id = cmd;
    other_id.id = 0x320;  // same bytes as a ParamWrite
    EXPECT_EQ(auth_.verify(other_id, 1, good), AuthVerdict::Forged);
    CanFrame shorter = cmd;
    shorter.dlc = 7;
    EXPECT_EQ(auth_.verify(shorter, 1, good), AuthVerdict::Forged);
    EXPECT_EQ(auth_.verify(cmd, 2, good), AuthVerdict::Forged);  // counter rewritten
    CommandAuthenticator other_epoch(key_, kEpoch + 1);            // recorded in another boot
    EXPECT_EQ(other_epoch.verify(cmd, 1, good), AuthVerdict::Forged);
    CommandAuthenticator other_key(key_from(2), kEpoch);
    EXPECT_EQ(other_key.verify(cmd, 1, good), AuthVerdict::Forged);
    EXPECT_EQ(auth_.counts().forged, static_cast<uint32_t>(forged + 3));
    EXPECT_EQ(auth_.verify(cmd, 1, good), AuthVerdict::Accepted);
}

TEST_F(Gate, ReplayedCommandsAreRejectedAndCounted) {
    const CanFrame a = posture_setpoint(1);
    const CanFrame b = posture_setpoint(2);
    ASSERT_EQ(send(a, 10), GateResult::Released);
    ASSERT_EQ(send(b, 11), GateResult::Released);
    EXPECT_EQ(send(b, 11), GateResult::Rejected);  // the same frame pair again
    EXPECT_EQ(send(a, 10), GateResult::Rejected);  // an older one
    EXPECT_EQ(send(a, 1), GateResult::Rejected);
    EXPECT_EQ(auth_.counts().replayed, 3u);
    EXPECT_EQ(auth_.counts().forged, 0u);
    EXPECT_EQ(send(a, 12), GateResult::Released);  // fresh again
    EXPECT_EQ(auth_.last_counter(), 12u);
}

TEST_F(Gate, CountersTooFarAheadAreStale) {
    const CanFrame a = posture_setpoint(4);
    ASSERT_EQ(send(a, 100), GateResult::Released);
    EXPECT_EQ(send(a, 100 + kFreshnessWindow + 1), GateResult::Rejected);
    EXPECT_EQ(send(a, 0xFFFFFFFFu), GateResult::Rejected);
    EXPECT_EQ(auth_.counts().stale, 2u);
    EXPECT_EQ(auth_.last_counter(), 100u);
    EXPECT_EQ(send(a, 100 + kFreshnessWindow), GateResult::Released);  // the window's edge
    // First frame of a boot: counters start at 1, so one far ahead of 0 is stale too.
    CommandAuthenticator fresh(key_, kEpoch);
    EXPECT_EQ(fresh.verify(a, kFreshnessWindow + 1, command_mac(key_, {kEpoch, a.id, a.dlc, a.data, kFreshnessWindow + 1})),
              AuthVerdict::Stale);
}

TEST_F(Gate, EstopIsAlwaysAcceptedWithoutMacEvenWithoutAKey) {
    CommandAuthenticator keyless;
    CanFrame estop;
    estop.id = kEstopId;
    estop.dlc = 2;
    estop.data[0] = 0xAB;  // whatever its E2E bytes say: the codec judges them, not the MAC
    CanFrame out{};
    EXPECT_EQ(keyless.on_frame(estop, out), GateResult::Estop);
    EXPECT_EQ(auth_.on_frame(estop, out), GateResult::Estop);
    // Even between a command and its tag, and without disturbing that pair.
    const CanFrame cmd = posture_setpoint(6);
    EXPECT_EQ(auth_.on_frame(cmd, out), GateResult::Held);
    EXPECT_EQ(auth_.on_frame(estop, out), GateResult::Estop);
    EXPECT_EQ(auth_.on_frame(make_auth_tag(key_, kEpoch, cmd, 1), out), GateResult::Released);
    EXPECT_EQ(auth_.counts().estop, 2u);
    EXPECT_EQ(keyless.counts().estop, 1u);
}

TEST_F(Gate, WithoutAKeyEveryCommandIsRefused) {
    CommandAuthenticator keyless;
    const CanFrame cmd = posture_setpoint(8);
    CanFrame out{};
    EXPECT_EQ(keyless.on_frame(cmd, out), GateResult::Held);
    EXPECT_EQ(keyless.on_frame(make_auth_tag(key_, kEpoch, cmd, 1), out), GateResult::Rejected);
    EXPECT_EQ(keyless.counts().no_key, 1u);
    EXPECT_EQ(keyless.counts().accepted, 0u);
}

TEST_F(Gate, UntaggedOrphanedAndMalformedAreCountedAndOtherFramesPass) {
    CanFrame out{};
    const CanFrame a = posture_setpoint(1);
    const CanFrame b = posture_setpoint(2);
    EXPECT_EQ(auth_.on_frame(a, out), GateResult::Held);
    EXPECT_EQ(auth_.on_frame(b, out), GateResult::Held);  // a never got its tag
    // a's tag now arrives: it does not authenticate b.
    EXPECT_EQ(auth_.on_frame(make_auth_tag(key_, kEpoch, a, 1), out), GateResult::Rejected);
    EXPECT_EQ(auth_.counts().untagged, 1u);
    EXPECT_EQ(auth_.counts().forged, 1u);
    EXPECT_EQ(auth_.on_frame(make_auth_tag(key_, kEpoch, a, 2), out), GateResult::Rejected);
    EXPECT_EQ(auth_.counts().orphan_tag, 1u);
    CanFrame short_tag = make_auth_tag(key_, kEpoch, a, 3);
    short_tag.dlc = 7;
    EXPECT_EQ(auth_.on_frame(a, out), GateResult::Held);
    EXPECT_EQ(auth_.on_frame(short_tag, out), GateResult::Rejected);
    EXPECT_EQ(auth_.counts().malformed_tag, 1u);
    CanFrame joints;
    joints.id = 0x110;
    joints.dlc = 8;
    EXPECT_EQ(auth_.on_frame(joints, out), GateResult::PassThrough);
    EXPECT_EQ(auth_.counts().accepted, 0u);
    for (uint32_t id : {0x300u, 0x301u, 0x310u, 0x311u, 0x320u}) EXPECT_TRUE(requires_authentication(id));
    for (uint32_t id : {0x000u, 0x110u, 0x210u, 0x321u, 0x400u}) EXPECT_FALSE(requires_authentication(id));
}

// ---- key record and provisioning ----

class KeyStore : public testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_key_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
        emu_ = std::make_unique<sim::FlashEmulator>(path_, 3);
    }
    void TearDown() override {
        emu_.reset();
        std::remove(path_.c_str());
    }
    void reboot() {
        emu_.reset();
        emu_ = std::make_unique<sim::FlashEmulator>(path_, 3);
    }
    static constexpr uint32_t kKeySector = 2;  // after the two parameter banks
    std::string path_;
    std::unique_ptr<sim::FlashEmulator> emu_;
};

TEST_F(KeyStore, ProvisionOnceThenRefuseOverwriteUnlessPhysical) {
    SipHashKey k{};
    EXPECT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Absent);
    const SipHashKey first = key_from(11);
    EXPECT_EQ(provision_key(emu_->device(), kKeySector, first, {}), ProvisionResult::Written);
    reboot();
    ASSERT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Present);
    EXPECT_EQ(std::vector<uint8_t>(k.bytes, k.bytes + 16), std::vector<uint8_t>(first.bytes, first.bytes + 16));

    const SipHashKey second = key_from(12);
    const uint64_t ops = emu_->operations();
    EXPECT_EQ(provision_key(emu_->device(), kKeySector, second, {}), ProvisionResult::RefusedKeyPresent);
    EXPECT_EQ(emu_->operations(), ops);  // flash untouched
    ASSERT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Present);
    EXPECT_EQ(key_fingerprint(k), key_fingerprint(first));

    EXPECT_EQ(provision_key(emu_->device(), kKeySector, second, {true}), ProvisionResult::Written);
    ASSERT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Present);
    EXPECT_EQ(key_fingerprint(k), key_fingerprint(second));

    SipHashKey zeros{};
    EXPECT_EQ(provision_key(emu_->device(), kKeySector, zeros, {true}), ProvisionResult::RefusedWeakKey);
}

TEST_F(KeyStore, CorruptKeyRecordIsNoKeyAndMayBeProvisionedAgain) {
    ASSERT_EQ(provision_key(emu_->device(), kKeySector, key_from(21), {}), ProvisionResult::Written);
    std::vector<uint8_t> img = emu_->image();
    img[storage::sector_address(kKeySector) + storage::kRecordHeaderBytes + 3] ^= 0x04;  // a key bit
    emu_->load_image(img);
    SipHashKey k{};
    EXPECT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Corrupt);
    EXPECT_EQ(provision_key(emu_->device(), kKeySector, key_from(22), {}), ProvisionResult::Written);
    EXPECT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Present);
}

TEST_F(KeyStore, PowerCutDuringProvisioningNeverYieldsAWrongKey) {
    const SipHashKey key = key_from(31);
    const uint32_t ops = storage::record_operation_count(kKeyPayloadBytes);
    const std::vector<uint8_t> blank = emu_->image();
    int cuts = 0;
    for (uint32_t op = 0; op < ops; ++op) {
        const uint32_t steps = op == 0 ? sim::kEraseCutSteps : sim::kProgramCutSteps;
        for (uint32_t p = 0; p < steps; ++p) {
            emu_->load_image(blank);
            emu_->arm_power_cut(emu_->operations() + op, p, sim::TornBits::Arbitrary, op * 16u + p);
            EXPECT_NE(provision_key(emu_->device(), kKeySector, key, {}), ProvisionResult::Written);
            reboot();
            SipHashKey k{};
            const KeyStatus s = load_key(emu_->device(), kKeySector, k);
            if (s == KeyStatus::Present) {
                EXPECT_EQ(key_fingerprint(k), key_fingerprint(key));
            }
            // Whatever the cut left, provisioning can be done again.
            if (s != KeyStatus::Present) {
                EXPECT_EQ(provision_key(emu_->device(), kKeySector, key, {}), ProvisionResult::Written);
            }
            ++cuts;
        }
    }
    std::printf("key provisioning cut points: %d\n", cuts);
    EXPECT_EQ(cuts, static_cast<int>(sim::kEraseCutSteps + (ops - 1) * sim::kProgramCutSteps));
}

TEST_F(KeyStore, ProvisionedOverCanThenCommandsVerifyWithThatKeyAfterReboot) {
    const SipHashKey key = key_from(41);
    CanFrame frames[3];
    KeyProvisioning::make_frames(key, frames);
    {
        KeyProvisioning prov(emu_->device(), kKeySector, {});
        EXPECT_EQ(prov.on_frame(frames[0]), ProvisioningStep::PartAccepted);
        EXPECT_EQ(prov.on_frame(frames[1]), ProvisioningStep::PartAccepted);
        EXPECT_EQ(prov.on_frame(frames[2]), ProvisioningStep::Done);
        EXPECT_EQ(prov.result(), ProvisionResult::Written);
    }
    // Parameters saved after provisioning live in their own sectors and leave the key alone.
    storage::ParamStoreLayout layout{{0, 1}};
    ASSERT_TRUE(storage::save_params(emu_->device(), layout, default_params<Q16>()).ok());
    ASSERT_TRUE(storage::save_params(emu_->device(), layout, default_params<Q16>()).ok());
    reboot();

    SipHashKey loaded{};
    ASSERT_EQ(load_key(emu_->device(), kKeySector, loaded), KeyStatus::Present);
    CommandAuthenticator robot(loaded, kEpoch);
    const CanFrame cmd = posture_setpoint(5);
    CanFrame out{};
    robot.on_frame(cmd, out);
    EXPECT_EQ(robot.on_frame(make_auth_tag(key, kEpoch, cmd, 1), out), GateResult::Released);
    robot.on_frame(cmd, out);
    EXPECT_EQ(robot.on_frame(make_auth_tag(key_from(42), kEpoch, cmd, 2), out), GateResult::Rejected);
    EXPECT_EQ(robot.counts().forged, 1u);

    // A second provisioning over CAN, without the strap, is refused and the key stays.
    CanFrame other[3];
    KeyProvisioning::make_frames(key_from(43), other);
    KeyProvisioning again(emu_->device(), kKeySector, {});
    again.on_frame(other[0]);
    again.on_frame(other[1]);
    EXPECT_EQ(again.on_frame(other[2]), ProvisioningStep::Done);
    EXPECT_EQ(again.result(), ProvisionResult::RefusedKeyPresent);
    ASSERT_EQ(load_key(emu_->device(), kKeySector, loaded), KeyStatus::Present);
    EXPECT_EQ(key_fingerprint(loaded), key_fingerprint(key));
}

TEST_F(KeyStore, GarbledOrOutOfOrderProvisioningFramesWriteNothing) {
    const SipHashKey key = key_from(51);
    CanFrame frames[3];
    KeyProvisioning::make_frames(key, frames);
    KeyProvisioning prov(emu_->device(), kKeySector, {});
    EXPECT_EQ(prov.on_frame(frames[1]), ProvisioningStep::BadFrame);  // part 1 first
    EXPECT_EQ(prov.on_frame(frames[0]), ProvisioningStep::PartAccepted);
    CanFrame garbled = frames[1];
    garbled.data[4] ^= 0x20;
    EXPECT_EQ(prov.on_frame(garbled), ProvisioningStep::PartAccepted);
    EXPECT_EQ(prov.on_frame(frames[2]), ProvisioningStep::BadFingerprint);
    EXPECT_EQ(emu_->operations(), 0u);
    SipHashKey k{};
    EXPECT_EQ(load_key(emu_->device(), kKeySector, k), KeyStatus::Absent);
    CanFrame joints;
    joints.id = 0x110;
    EXPECT_EQ(prov.on_frame(joints), ProvisioningStep::NotMine);
}

}  // namespace
}  // namespace mht::security
