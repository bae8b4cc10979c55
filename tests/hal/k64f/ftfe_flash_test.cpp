// The K64F FTFE driver's command sequence (hal/k64f/ftfe_sequence.hpp, the code the board
// runs) against a model of the controller (ftfe_fake.hpp): register protocol and byte order,
// error handling and the watchdog budget while a command runs. The FlashDevice contract the
// storage users rely on: ftfe_flash_contract_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "firmware/params/param_validation.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_record.hpp"
#include "firmware/params/param_codec.hpp"
#include "firmware/params/param_store.hpp"
#include "firmware/storage/record.hpp"
#include "hal/k64f/ftfe_flash.hpp"
#include "hal/k64f/ftfe_sequence.hpp"
#include "tests/hal/k64f/ftfe_fake.hpp"
#include "tests/firmware/params/param_variants.hpp"

namespace mht::k64f {
namespace {

using storage::FlashResult;
using storage::kPhraseBytes;
using storage::kSectorBytes;
using test::FakeFtfe;

// Loads FCCOB and launches by hand, as the RM describes, without the driver.
void launch_by_hand(FakeFtfe& f, uint8_t command, uint32_t address, const uint8_t (&data)[8]) {
    f.write_fccob(0, command);
    f.write_fccob(1, static_cast<uint8_t>(address >> 16));
    f.write_fccob(2, static_cast<uint8_t>(address >> 8));
    f.write_fccob(3, static_cast<uint8_t>(address));
    for (uint8_t i = 0; i < 8; ++i) f.write_fccob(static_cast<uint8_t>(4 + i), data[i]);
    f.write_fstat(kFstatCcif);
    while ((f.fstat() & kFstatCcif) == 0) {
    }
}

TEST(FtfeFake, FollowsTheManualsRegisterProtocol) {
    FakeFtfe f;
    // FCCOB4..B = 0x44 .. 0xBB: bytes 0..3 at address + 0..3 are FCCOB7..4, 4..7 FCCOBB..8.
    const uint8_t data[8] = {0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xAA, 0xBB};
    launch_by_hand(f, kFtfeCmdProgramPhrase, kStorageBase + 0x1010, data);
    const uint8_t expected[8] = {0x77, 0x66, 0x55, 0x44, 0xBB, 0xAA, 0x99, 0x88};
    for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(f.image()[0x1010 + i], expected[i]) << i;
    EXPECT_EQ(f.status(), kFstatCcif);
    // Programming only clears bits (AND).
    const uint8_t more[8] = {0x0F, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xF0};
    launch_by_hand(f, kFtfeCmdProgramPhrase, kStorageBase + 0x1010, more);
    EXPECT_EQ(f.image()[0x1010 + 3], 0x44 & 0x0F);
    EXPECT_EQ(f.image()[0x1010 + 4], 0xB0);
    // Misaligned, outside the window, unknown command: ACCERR, nothing changes.
    launch_by_hand(f, kFtfeCmdProgramPhrase, kStorageBase + 0x1014, data);
    EXPECT_EQ(f.status(), kFstatCcif | kFstatAccerr);
    // A launch while ACCERR is set is ignored, until it is cleared by writing 1.
    launch_by_hand(f, kFtfeCmdEraseSector, kStorageBase + 0x1000, data);
    EXPECT_EQ(f.ignored_launches(), 1u);
    EXPECT_EQ(f.image()[0x1010], 0x77);
    f.write_fstat(kFstatAccerr);
    EXPECT_EQ(f.status(), kFstatCcif);
    launch_by_hand(f, kFtfeCmdEraseSector, kStorageBase - kSectorBytes, data);
    EXPECT_EQ(f.status() & kFstatAccerr, kFstatAccerr);
    f.write_fstat(kFstatAccerr);
    launch_by_hand(f, 0x42, kStorageBase, data);
    EXPECT_EQ(f.status() & kFstatAccerr, kFstatAccerr);
    f.write_fstat(kFstatAccerr);
    launch_by_hand(f, kFtfeCmdEraseSector, kStorageBase + 0x1000, data);
    EXPECT_EQ(f.status(), kFstatCcif);
    for (uint32_t i = 0; i < kSectorBytes; ++i) ASSERT_EQ(f.image()[0x1000 + i], 0xFF) << i;
    // FCCOB is locked while a command runs; a window read then collides.
    f.write_fccob(0, kFtfeCmdProgramPhrase);
    f.write_fstat(kFstatCcif);
    ASSERT_TRUE(f.running());
    f.write_fccob(0, 0x42);
    EXPECT_EQ(f.ignored_fccob_writes(), 1u);
    EXPECT_EQ(f.window_byte(0), 0x5A);
    EXPECT_EQ(f.status() & kFstatRdcolerr, kFstatRdcolerr);
}

TEST(FtfeFlash, EraseProgramReadRoundTripInTheManualsByteOrder) {
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0x00));
    const storage::FlashDevice dev = f.device();
    for (uint32_t s = 0; s < kStorageSectors; ++s) {
        ASSERT_EQ(storage::flash_erase(dev, s), FlashResult::Ok) << s;
        const test::FtfeLaunch& l = f.launches().back();
        EXPECT_EQ(l.command, kFtfeCmdEraseSector);
        EXPECT_EQ(l.address, kStorageBase + s * kSectorBytes);
        EXPECT_TRUE(l.completed);
    }
    for (uint8_t b : f.image()) ASSERT_EQ(b, 0xFF);

    const uint8_t phrase[8] = {0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88};
    const uint32_t address = 2 * kSectorBytes + 0x208;
    ASSERT_EQ(storage::flash_program(dev, address, phrase), FlashResult::Ok);
    const test::FtfeLaunch& l = f.launches().back();
    EXPECT_EQ(l.command, kFtfeCmdProgramPhrase);
    EXPECT_EQ(l.address, 0xFD208u);
    // RM Program Phrase: FCCOB7..4 = bytes 0..3, FCCOBB..8 = bytes 4..7 (big-endian words).
    EXPECT_EQ(l.fccob[7], 0x11);
    EXPECT_EQ(l.fccob[6], 0x22);
    EXPECT_EQ(l.fccob[5], 0x33);
    EXPECT_EQ(l.fccob[4], 0x44);
    EXPECT_EQ(l.fccob[0xB], 0x55);
    EXPECT_EQ(l.fccob[0xA], 0x66);
    EXPECT_EQ(l.fccob[0x9], 0x77);
    EXPECT_EQ(l.fccob[0x8], 0x88);
    for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(f.image()[address + i], phrase[i]) << i;
    uint8_t back[12] = {};
    ASSERT_EQ(storage::flash_read(dev, address - 2, back, 12), FlashResult::Ok);
    EXPECT_EQ(back[0], 0xFF);
    EXPECT_EQ(back[1], 0xFF);
    EXPECT_EQ(std::memcmp(back + 2, phrase, 8), 0);
    EXPECT_EQ(back[10], 0xFF);
    // The last phrase of the window, and the cache invalidated after every command.
    ASSERT_EQ(storage::flash_program(dev, kWindowBytes - kPhraseBytes, phrase), FlashResult::Ok);
    EXPECT_EQ(f.launches().back().address, 0xFFFF8u);
    EXPECT_EQ(f.cache_invalidations(), f.launches().size());
    EXPECT_EQ(f.bad_window_reads(), 0u);
    EXPECT_EQ(f.status(), kFstatCcif);
}

TEST(FtfeFlash, ClearsStaleErrorsBeforeLaunching) {
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0x00));
    f.set_stale_status(kFstatAccerr | kFstatFpviol | kFstatRdcolerr);
    ASSERT_EQ(storage::flash_erase(f.device(), 1), FlashResult::Ok);
    EXPECT_EQ(f.ignored_launches(), 0u);
    ASSERT_EQ(f.launches().size(), 1u);
    EXPECT_EQ(f.image()[kSectorBytes], 0xFF);
    EXPECT_EQ(f.image()[0], 0x00);
    // Exactly: clear the three sticky bits (CCIF written 0), then launch.
    ASSERT_EQ(f.fstat_writes().size(), 2u);
    EXPECT_EQ(f.fstat_writes()[0], kFstatAccerr | kFstatFpviol | kFstatRdcolerr);
    EXPECT_EQ(f.fstat_writes()[1], kFstatCcif);
}

TEST(FtfeFlash, EachErrorFlagIsADeviceErrorAndTheNextCommandStillRuns) {
    const uint8_t phrase[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    for (uint8_t bit : {kFstatAccerr, kFstatFpviol, kFstatRdcolerr, kFstatMgstat0}) {
        FakeFtfe f;
        f.error_command = 0;
        f.error_bits = bit;
        const storage::FlashDevice dev = f.device();
        EXPECT_EQ(storage::flash_program(dev, 0, phrase), FlashResult::DeviceError) << int{bit};
        EXPECT_EQ(storage::flash_program(dev, 8, phrase), FlashResult::Ok) << int{bit};
        EXPECT_EQ(f.ignored_launches(), 0u);
    }
    // The natural causes: a protected sector (FPVIOL, nothing erased), a verify failure.
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0x00));
    f.protected_sector[3] = true;
    f.verify_fail_command = 1;
    const storage::FlashDevice dev = f.device();
    EXPECT_EQ(storage::flash_erase(dev, 3), FlashResult::DeviceError);
    EXPECT_EQ(f.status() & kFstatFpviol, kFstatFpviol);
    EXPECT_EQ(f.image()[3 * kSectorBytes], 0x00);
    EXPECT_EQ(storage::flash_erase(dev, 4), FlashResult::DeviceError);
    EXPECT_EQ(f.status() & kFstatMgstat0, kFstatMgstat0);
    EXPECT_EQ(storage::flash_erase(dev, 0), FlashResult::Ok);
    EXPECT_EQ(f.status(), kFstatCcif);  // MGSTAT0 is the last command's
}

TEST(FtfeFlash, RefusesBadRequestsWithoutLaunching) {
    FakeFtfe f;
    const storage::FlashDevice dev = f.device();
    const uint8_t phrase[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    EXPECT_EQ(storage::flash_erase(dev, kStorageSectors), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_erase(dev, 0xFFFFFFFFu), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_program(dev, kWindowBytes, phrase), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_program(dev, kWindowBytes - 4, phrase), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_program(dev, 0xFFFFFFF8u, phrase), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_program(dev, 4, phrase), FlashResult::Misaligned);
    EXPECT_EQ(storage::flash_program(dev, 0x101, phrase), FlashResult::Misaligned);
    uint8_t out[16];
    EXPECT_EQ(storage::flash_read(dev, kWindowBytes - 8, out, 16), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_read(dev, kWindowBytes + 1, out, 0), FlashResult::OutOfRange);
    EXPECT_EQ(storage::flash_read(dev, kWindowBytes, out, 0), FlashResult::Ok);
    EXPECT_TRUE(f.launches().empty());
    EXPECT_TRUE(f.fstat_writes().empty());
    // Not erased: one programmed byte (0xFF phrases count as blank) is enough to refuse.
    ASSERT_EQ(storage::flash_program(dev, 64, phrase), FlashResult::Ok);
    EXPECT_EQ(storage::flash_program(dev, 64, phrase), FlashResult::NotErased);
    f.image()[77] = 0xFE;
    EXPECT_EQ(storage::flash_program(dev, 72, phrase), FlashResult::NotErased);
    EXPECT_EQ(f.launches().size(), 1u);
    EXPECT_EQ(f.bad_window_reads(), 0u);
}

// Watchdog budget. The clock starts just before its 2^32 wrap, as it will on a board that has
// been up for 71 minutes.
constexpr uint32_t kNearWrap = 0xFFFFFFFFu - 100'000u;

TEST(FtfeWatchdog, A300MsCommandIsFedOnlyForTheFirst250Ms) {
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0xFF), kNearWrap);
    f.slow_command = 0;
    f.slow_us = 300'000;
    ASSERT_EQ(storage::flash_erase(f.device(), 2), FlashResult::Ok);
    const test::FtfeLaunch& l = f.launches().at(0);
    ASSERT_TRUE(l.completed);
    // One feed per poll (10 us) while under the budget, none after it.
    EXPECT_GE(l.last_feed_us, kCommandBudgetUs - 2 * f.poll_us);
    EXPECT_LT(l.last_feed_us, kCommandBudgetUs);
    EXPECT_NEAR(static_cast<double>(l.feeds), kCommandBudgetUs / f.poll_us, 2.0);
    EXPECT_EQ(f.feeds(), l.feeds);
    // The unfed tail is the 50 ms after the budget.
    EXPECT_GE(l.max_feed_gap_us, 300'000u - kCommandBudgetUs);
    EXPECT_LE(l.max_feed_gap_us, 300'000u - kCommandBudgetUs + 2 * f.poll_us);
    std::printf("300 ms command: %u feeds, last at %u us, longest unfed %u us\n", l.feeds,
                l.last_feed_us, l.max_feed_gap_us);
}

TEST(FtfeWatchdog, A14MsEraseIsFedThroughout) {
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0xFF), kNearWrap);
    ASSERT_EQ(storage::flash_erase(f.device(), 0), FlashResult::Ok);
    const test::FtfeLaunch& l = f.launches().at(0);
    ASSERT_TRUE(l.completed);
    EXPECT_NEAR(static_cast<double>(l.feeds), 14'000.0 / f.poll_us, 2.0);
    EXPECT_GE(l.last_feed_us, 14'000u - 2 * f.poll_us);
    EXPECT_LE(l.max_feed_gap_us, 2 * f.poll_us);
}

TEST(FtfeWatchdog, AHungControllerLetsThe100MsWatchdogResetAfterTheBudget) {
    // The datasheet's worst-case erase (~115 ms) is longer than the watchdog and survives it.
    {
        FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0xFF), kNearWrap);
        f.watchdog_timeout_us = 100'000;
        f.slow_command = 0;
        f.slow_us = 115'000;
        EXPECT_EQ(storage::flash_erase(f.device(), 0), FlashResult::Ok);
        EXPECT_FALSE(f.watchdog_reset());
    }
    // A command that never completes: fed until 250 ms, reset 100 ms later.
    FakeFtfe f(std::vector<uint8_t>(kWindowBytes, 0xFF), kNearWrap);
    f.watchdog_timeout_us = 100'000;
    f.slow_command = 0;
    f.slow_us = test::kNever;
    EXPECT_EQ(storage::flash_erase(f.device(), 0), FlashResult::DeviceError);
    ASSERT_TRUE(f.watchdog_reset());
    EXPECT_FALSE(f.gave_up());
    const uint32_t reset_after = f.reset_at_us() - f.launches().at(0).start_us;
    EXPECT_GE(reset_after, kCommandBudgetUs + 100'000u - 2 * f.poll_us);
    EXPECT_LE(reset_after, kCommandBudgetUs + 100'000u + 2 * f.poll_us);
    std::printf("hung command: watchdog reset %u us after the launch\n", reset_after);
}

}  // namespace
}  // namespace mht::k64f
