// FirmwareBootReport (issue 18 items 9 and 14): a board with flash reports, every second, the
// installed key's fingerprint (never the key) and the last reset's reason; and the boot
// refuses what it must: the development key on a board that says so, a key whose epoch log
// was erased.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "firmware/app/boot_report.hpp"
#include "firmware/app/can_io.hpp"
#include "firmware/app/command_auth_boot.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace {

using namespace mht;
using security::SipHashKey;

constexpr uint32_t kKeySector = 0;

class BootReportTest : public testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_boot_report_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
        emu_ = std::make_unique<sim::FlashEmulator>(path_, 5);
    }
    void TearDown() override {
        emu_.reset();
        std::remove(path_.c_str());
    }
    CommandAuthStore store() { return {emu_->device(), kKeySector, {1, 2}}; }
    void provision(const SipHashKey& key) {
        ASSERT_EQ(security::provision_key(emu_->device(), kKeySector, key, {}),
                  security::ProvisionResult::Written);
        ASSERT_TRUE(security::bind_epoch_to_key(emu_->device(), store().epoch_sectors,
                                                security::key_fingerprint(key))
                        .ok());
    }
    std::string path_;
    std::unique_ptr<sim::FlashEmulator> emu_;
};

SipHashKey key_from(uint8_t seed) {
    SipHashKey k{};
    for (uint8_t i = 0; i < 16; ++i) k.bytes[i] = static_cast<uint8_t>(seed * 31 + i * 7 + 1);
    return k;
}

const SipHashKey kDevelopmentKey{{'m', 'h', 't', '-', 'd', 'e', 'v', '-', 'k', 'e', 'y', '-', 's', 'i', 'm', '!'}};

struct Decoded {
    int frames = 0;
    uint32_t reason = 0, key_state = 0, strap = 0, fingerprint = 0, pc = 0;
};

// Runs `ticks` ticks of the transmit path and decodes the FirmwareBootReport frames.
Decoded run(CanIo& io, int ticks) {
    Decoded d;
    StepOutputs<Q16> out{};
    can::CanFrame frames[CanIo::kMaxTxFrames];
    for (int t = 0; t < ticks; ++t) {
        const int n = io.make_frames(out, 100, frames, CanIo::kMaxTxFrames);
        for (int i = 0; i < n; ++i) {
            const can::CanFrame& f = frames[i];
            if (f.id != can::can_id::FirmwareBootReport) continue;
            ++d.frames;
            EXPECT_EQ(f.dlc, 8);
            d.reason = f.data[0] & 0xFu;
            d.key_state = (f.data[0] >> 4) & 0x7u;
            d.strap = f.data[0] >> 7;
            d.fingerprint = uint32_t{f.data[1]} | (uint32_t{f.data[2]} << 8) |
                            (uint32_t{f.data[3]} << 16) | (uint32_t{f.data[4]} << 24);
            d.pc = uint32_t{f.data[5]} | (uint32_t{f.data[6]} << 8) | (uint32_t{f.data[7]} << 16);
        }
    }
    return d;
}

TEST_F(BootReportTest, ReportsTheInstalledKeysFingerprintAndTheFaultResetEverySecond) {
    const SipHashKey key = key_from(3);
    provision(key);
    CanIo io;
    const CommandAuthBoot boot = boot_command_auth(io, store(), {});
    ASSERT_TRUE(boot.epoch.ok());
    EXPECT_EQ(io.auth_state(), can::AuthState::Ready);
    const BootReset reset{can::ResetReason::HardFault, 0x00012345u};
    io.set_boot_report(make_boot_report(reset, boot, true));
    const Decoded d = run(io, 1000);  // 10 s at 100 Hz
    EXPECT_EQ(d.frames, 10);  // the catalogue's 1000 ms
    EXPECT_EQ(d.reason, static_cast<uint32_t>(can::ResetReason::HardFault));
    EXPECT_EQ(d.key_state, static_cast<uint32_t>(can::KeyState::Present));
    EXPECT_EQ(d.strap, 1u);
    EXPECT_EQ(d.fingerprint, security::key_fingerprint(key));
    EXPECT_EQ(d.pc, 0x012345u);
}

TEST_F(BootReportTest, UnprovisionedReportsAbsentAndNoFingerprint) {
    CanIo io;
    const CommandAuthBoot boot = boot_command_auth(io, store(), {});
    io.set_boot_report(make_boot_report(BootReset{}, boot, false));
    const Decoded d = run(io, 200);
    EXPECT_EQ(d.frames, 2);
    EXPECT_EQ(d.key_state, static_cast<uint32_t>(can::KeyState::Absent));
    EXPECT_EQ(d.fingerprint, 0u);
    EXPECT_EQ(d.reason, static_cast<uint32_t>(can::ResetReason::PowerOn));
    EXPECT_EQ(d.pc, 0u);
}

// Item 9: the development key found in flash (written by SWD, or before the update) keys
// nothing on a board that refuses it, and is reported as such.
TEST_F(BootReportTest, DevelopmentKeyInFlashIsRefusedOnABoardThatSaysSo) {
    provision(kDevelopmentKey);
    CanIo io;
    const CommandAuthBoot boot = boot_command_auth(io, store(), {false, true});
    EXPECT_TRUE(boot.development_key_refused);
    EXPECT_EQ(io.auth_state(), can::AuthState::NoKey);
    io.set_boot_report(make_boot_report(BootReset{}, boot, false));
    EXPECT_EQ(run(io, 100).key_state, static_cast<uint32_t>(can::KeyState::DevelopmentRefused));
}

// Item 8 at the boot: a key whose epoch log was erased fails closed (NoEpoch), whatever
// number the erased log would have restarted at.
TEST_F(BootReportTest, KeyWithAnErasedEpochLogFailsClosed) {
    provision(key_from(4));
    for (uint32_t s : store().epoch_sectors) ASSERT_EQ(emu_->erase_sector(s), storage::FlashResult::Ok);
    CanIo io;
    const CommandAuthBoot boot = boot_command_auth(io, store(), {});
    EXPECT_EQ(boot.key, security::KeyStatus::Present);
    EXPECT_EQ(boot.epoch.status, security::EpochStatus::NoBoundEpoch);
    EXPECT_EQ(io.auth_state(), can::AuthState::NoEpoch);
}

}  // namespace
