// The boot epoch: new at every boot, never handed out twice whatever a power cut or a corrupt
// record does, bound to the key, and cheap on flash wear (boot_epoch.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "firmware/security/boot_epoch.hpp"
#include "firmware/storage/record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::security {
namespace {

constexpr uint32_t kBanks[2] = {3, 4};  // after the parameter banks and the key sector
constexpr uint32_t kSectors = 5;
constexpr uint32_t kSlots = storage::kSectorBytes / kEpochSlotBytes;
constexpr EpochKey kNoKey{};

class BootEpoch : public testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_epoch_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
    }
    void TearDown() override { std::remove(path_.c_str()); }
    // Boots `n` times with no key; returns the last epoch.
    uint32_t boot_times(int n, const EpochKey& key = kNoKey) {
        uint32_t last = 0;
        sim::FlashEmulator emu(path_, kSectors);
        for (int i = 0; i < n; ++i) {
            const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, key);
            EXPECT_TRUE(r.ok());
            last = r.epoch;
        }
        return last;
    }
    std::string path_;
};

// Counts erases per sector on the way to the emulator.
struct EraseCounter {
    storage::FlashDevice inner;
    uint32_t erases[kSectors] = {};
    storage::FlashDevice device() {
        storage::FlashDevice d = inner;
        d.context = this;
        d.erase_sector = [](void* c, uint32_t s) {
            auto* self = static_cast<EraseCounter*>(c);
            if (s < kSectors) ++self->erases[s];
            return self->inner.erase_sector(self->inner.context, s);
        };
        d.program_phrase = [](void* c, uint32_t a, const uint8_t* p) {
            auto* self = static_cast<EraseCounter*>(c);
            return self->inner.program_phrase(self->inner.context, a, p);
        };
        d.read = [](void* c, uint32_t a, uint8_t* o, uint32_t n) {
            auto* self = static_cast<EraseCounter*>(c);
            return self->inner.read(self->inner.context, a, o, n);
        };
        return d;
    }
};

TEST_F(BootEpoch, EachBootGetsTheNextNumberAcrossReopens) {
    for (uint32_t boot = 1; boot <= 6; ++boot) {
        sim::FlashEmulator emu(path_, kSectors);  // a reboot: the file reopened
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, kNoKey);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.epoch, boot);
    }
}

// Issue 18 item 11: a sector is guaranteed ~10^4 erase cycles. Requirement taken: the epoch
// log lasts >= 10^6 boots (a fault-reset loop every 0.1 s for > 1 day, or 30 boots a day for
// 90 years), i.e. <= 10^4 / 10^6 = 0.01 erases per sector per boot: <= 100 over 10^4 boots.
// (An erase at every boot, as before: 5000 per sector.)
TEST_F(BootEpoch, TenThousandBootsEraseEachSectorAtMostAHundredTimes) {
    sim::FlashEmulator emu(path_, kSectors);
    EraseCounter counter{emu.device()};
    const storage::FlashDevice dev = counter.device();
    constexpr uint32_t kBoots = 10'000;
    for (uint32_t boot = 1; boot <= kBoots; ++boot) {
        const BootEpochResult r = advance_boot_epoch(dev, kBanks, kNoKey);
        ASSERT_TRUE(r.ok());
        ASSERT_EQ(r.epoch, boot);
    }
    std::printf("erases over %u boots: sector %u: %u, sector %u: %u\n", kBoots, kBanks[0],
                counter.erases[kBanks[0]], kBanks[1], counter.erases[kBanks[1]]);
    EXPECT_LE(counter.erases[kBanks[0]], 100u);
    EXPECT_LE(counter.erases[kBanks[1]], 100u);
    for (uint32_t s = 0; s < kSectors; ++s) {
        if (s != kBanks[0] && s != kBanks[1]) EXPECT_EQ(counter.erases[s], 0u);
    }
}

TEST_F(BootEpoch, APowerCutAnywhereNeverReusesAnEpochHandedOut) {
    std::vector<uint8_t> state;
    uint32_t handed_out = 0;  // the highest epoch a completed boot used
    {
        sim::FlashEmulator emu(path_, kSectors);
        state = emu.image();
    }
    int cuts = 0;
    int erase_boots = 0;
    // Boots 1..4 (first records), then the boots around the sector switch (kSlots + 1 starts
    // the other sector) and the first appends after it.
    const std::vector<uint32_t> tested = {1, 2, 3, 4, kSlots - 1, kSlots, kSlots + 1, kSlots + 2};
    for (uint32_t boot = 1; boot <= kSlots + 2; ++boot) {
        const bool test_it = std::find(tested.begin(), tested.end(), boot) != tested.end();
        uint64_t ops = 0;
        {
            sim::FlashEmulator probe(path_, kSectors);
            probe.load_image(state);
            const uint64_t before = probe.operations();
            ASSERT_TRUE(advance_boot_epoch(probe.device(), kBanks, kNoKey).ok());
            ops = probe.operations() - before;
        }
        for (sim::TornBits torn : {sim::TornBits::Physical, sim::TornBits::Arbitrary}) {
            for (uint64_t op = 0; test_it && op < ops; ++op) {
                for (uint32_t p = 0; p < sim::kProgramCutSteps; ++p) {
                    bool erased = false;
                    {
                        sim::FlashEmulator emu(path_, kSectors);
                        emu.load_image(state);
                        emu.arm_power_cut(emu.operations() + op, p, torn, 1000u * op + p);
                        const BootEpochResult cut = advance_boot_epoch(emu.device(), kBanks, kNoKey);
                        ASSERT_FALSE(cut.ok());
                        erased = cut.erased;
                    }
                    sim::FlashEmulator rebooted(path_, kSectors);
                    const BootEpochResult r = advance_boot_epoch(rebooted.device(), kBanks, kNoKey);
                    ASSERT_TRUE(r.ok());
                    EXPECT_GT(r.epoch, handed_out) << "boot " << boot << " op " << op << " p " << p;
                    // At most the cut boot's number and one per slot the cut left unreadable
                    // (a torn erase: a whole sector).
                    EXPECT_LE(r.epoch, handed_out + 2 + (erased ? kSlots : 0));
                    ++cuts;
                }
            }
        }
        sim::FlashEmulator emu(path_, kSectors);
        emu.load_image(state);
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, kNoKey);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.epoch, handed_out + 1);
        if (r.erased) ++erase_boots;
        handed_out = r.epoch;
        state = emu.image();
    }
    std::printf("boot epoch cut points: %d\n", cuts);
    EXPECT_EQ(erase_boots, 1);  // only the switch to the other sector erased
    EXPECT_GT(cuts, 8 * 2 * 4 * static_cast<int>(sim::kProgramCutSteps));
}

// Item 8: a committed newest record whose cells changed (here: its payload, then its header)
// must not let the older epoch below it come back.
TEST_F(BootEpoch, ACorruptNewestRecordNeverBringsBackAnOldEpoch) {
    for (const uint32_t byte : {storage::kRecordHeaderBytes + 1u, 5u}) {
        std::remove(path_.c_str());
        const uint32_t last = boot_times(5);
        ASSERT_EQ(last, 5u);
        {
            sim::FlashEmulator emu(path_, kSectors);
            std::vector<uint8_t> img = emu.image();
            img[storage::sector_address(kBanks[0]) + 4 * kEpochSlotBytes + byte] ^= 0x10;
            emu.load_image(img);
        }
        sim::FlashEmulator emu(path_, kSectors);
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, kNoKey);
        ASSERT_TRUE(r.ok());
        EXPECT_GT(r.epoch, last) << "corrupt byte " << byte;
    }
}

// The same across the sector switch: the newest record is alone in the other sector.
TEST_F(BootEpoch, ACorruptFirstRecordOfTheOtherSectorNeverBringsBackAnOldEpoch) {
    const uint32_t last = boot_times(static_cast<int>(kSlots) + 1);
    ASSERT_EQ(last, kSlots + 1);
    {
        sim::FlashEmulator emu(path_, kSectors);
        std::vector<uint8_t> img = emu.image();
        img[storage::sector_address(kBanks[1]) + storage::kRecordHeaderBytes] ^= 0x01;
        emu.load_image(img);
    }
    for (int boot = 0; boot < 3; ++boot) {
        sim::FlashEmulator emu(path_, kSectors);
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, kNoKey);
        ASSERT_TRUE(r.ok());
        EXPECT_GT(r.epoch, last + static_cast<uint32_t>(boot));
    }
}

// Item 8: with a key present, an epoch log that is blank (erased) or bound to another key
// fails closed, and writes nothing.
TEST_F(BootEpoch, AKeyWithNoEpochBoundToItFailsClosed) {
    const EpochKey key{true, 0x12345678u};
    {
        sim::FlashEmulator emu(path_, kSectors);
        const uint64_t ops = emu.operations();
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, key);
        EXPECT_FALSE(r.ok());
        EXPECT_EQ(r.status, EpochStatus::NoBoundEpoch);
        EXPECT_EQ(emu.operations(), ops);
    }
    boot_times(3);  // unprovisioned boots: a log bound to no key (fingerprint 0)
    {
        sim::FlashEmulator emu(path_, kSectors);
        ASSERT_TRUE(bind_epoch_to_key(emu.device(), kBanks, 0xAAAA5555u).ok());
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, key);
        EXPECT_EQ(r.status, EpochStatus::NoBoundEpoch);
    }
}

// Provisioning binds the next epoch to the new key; rotating to the same key again (with the
// strap) continues the numbering instead of restarting it.
TEST_F(BootEpoch, ProvisioningBindsTheNextEpochAndNeverRestartsTheNumbering) {
    ASSERT_EQ(boot_times(3), 3u);  // unprovisioned boots
    const uint32_t fp = 0x0BADF00Du;
    sim::FlashEmulator emu(path_, kSectors);
    const BootEpochResult bound = bind_epoch_to_key(emu.device(), kBanks, fp);
    ASSERT_TRUE(bound.ok());
    EXPECT_EQ(bound.epoch, 4u);
    EXPECT_EQ(advance_boot_epoch(emu.device(), kBanks, {true, fp}).epoch, 5u);
    EXPECT_EQ(bind_epoch_to_key(emu.device(), kBanks, fp).epoch, 6u);
    EXPECT_EQ(advance_boot_epoch(emu.device(), kBanks, {true, fp}).epoch, 7u);
}

// Format 1 (one record per bank sector, no payload, before this log): a provisioned robot
// updated to this firmware continues its numbering with its key.
TEST_F(BootEpoch, FormatOneBanksContinueAfterTheUpdate) {
    {
        sim::FlashEmulator emu(path_, kSectors);
        for (int b = 0; b < 2; ++b) {
            storage::RecordHeader h;
            h.magic = kEpochMagic;
            h.version = kEpochFormatUnbound;
            h.length = 0;
            h.sequence = b == 0 ? 41u : 42u;
            const uint8_t none[1] = {0};
            ASSERT_EQ(storage::write_record(emu.device(), kBanks[b], h, none), storage::FlashResult::Ok);
        }
    }
    sim::FlashEmulator emu(path_, kSectors);
    const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks, {true, 0x11223344u});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.epoch, 43u);
    EXPECT_FALSE(r.erased);
    EXPECT_EQ(advance_boot_epoch(emu.device(), kBanks, {true, 0x11223344u}).epoch, 44u);
}

}  // namespace
}  // namespace mht::security
