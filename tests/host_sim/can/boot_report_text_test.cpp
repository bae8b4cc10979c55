// `mht_ctl boot`: the FirmwareBootReport the firmware sends (here: its own CanIo, the frame
// decoded as the console decodes it) printed as one readable line - the reset reason by name,
// the fault PC only when a fault handler recorded one, the key state, and the fingerprint as
// `mht_ctl --key FILE key` prints it (0x%08X of key_fingerprint()).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "firmware/app/boot_report.hpp"
#include "firmware/app/can_io.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/message_table.hpp"
#include "firmware/security/key_record.hpp"
#include "host_sim/can/boot_report_text.hpp"

namespace {

using namespace mht;
using namespace mht::can;

// The first FirmwareBootReport the firmware sends with this report installed.
std::optional<FirmwareBootReportMsg> sent(const FirmwareBootReportMsg& report) {
    CanIo io;
    io.set_boot_report(report);
    CanReceiver console(node_bit(Node::OPERATOR));
    CanFrame frames[CanIo::kMaxTxFrames];
    for (uint32_t tick = 0; tick < 200; ++tick) {  // 2 s at 100 Hz: the report is every 1 s
        const int n = io.make_frames(StepOutputs<Q16>{}, tick * 10, frames, CanIo::kMaxTxFrames);
        for (int i = 0; i < n; ++i) {
            FirmwareBootReportMsg m;
            if (console.decode(frames[i], tick * 10).read(m)) return m;
        }
    }
    return std::nullopt;
}

TEST(BootReportText, AHardFaultResetNamesThePcAndTheInstalledKeysFingerprint) {
    security::SipHashKey key{};
    for (uint8_t i = 0; i < 16; ++i) key.bytes[i] = static_cast<uint8_t>(0x40 + 3 * i);
    CommandAuthBoot auth;
    auth.key = security::KeyStatus::Present;
    auth.fingerprint = security::key_fingerprint(key);
    const auto m = sent(make_boot_report(BootReset{ResetReason::HardFault, 0x00012345u}, auth, true));
    ASSERT_TRUE(m.has_value());
    char fingerprint[16];
    std::snprintf(fingerprint, sizeof fingerprint, "0x%08X", security::key_fingerprint(key));
    EXPECT_EQ(hostcan::boot_report_line(*m),
              std::string("last reset: hard fault at pc 0x012345 | key: present, fingerprint ") +
                  fingerprint + " | provision strap: set");
}

TEST(BootReportText, APowerOnOfAnUnprovisionedBoardSaysSoWithNoPcOrFingerprint) {
    const auto m = sent(make_boot_report(BootReset{}, CommandAuthBoot{}, false));
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(hostcan::boot_report_line(*m),
              "last reset: power-on (or none known) | key: absent (never provisioned: authenticated "
              "commands refused) | provision strap: not set");
}

TEST(BootReportText, EveryReasonAndKeyStateHasAName) {
    for (int r = 0; r <= static_cast<int>(ResetReason::Other); ++r) {
        EXPECT_STRNE(hostcan::reset_reason_text(static_cast<ResetReason>(r)), "unknown") << r;
    }
    for (int s = 0; s <= static_cast<int>(KeyState::DevelopmentRefused); ++s) {
        EXPECT_STRNE(hostcan::key_state_text(static_cast<KeyState>(s)), "unknown") << s;
    }
    FirmwareBootReportMsg watchdog;
    watchdog.reset_reason = ResetReason::Watchdog;
    watchdog.fault_pc = 0x123;  // not a fault handler's: not shown
    EXPECT_EQ(hostcan::boot_report_line(watchdog).find("pc"), std::string::npos);
}

}  // namespace
