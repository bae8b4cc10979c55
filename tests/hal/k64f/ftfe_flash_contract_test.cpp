// The FlashDevice contract the storage users rely on, on the K64F FTFE driver's command
// sequence (hal/k64f/ftfe_sequence.hpp) against the model of the controller (ftfe_fake.hpp):
// the parameter store, the key record and the boot epoch saved and loaded across a reboot, a
// power cut at every command of a parameter save and of key provisioning.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "firmware/params/param_validation.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_provisioning.hpp"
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

constexpr storage::ParamStoreLayout kParamLayout{{kParamSectors[0], kParamSectors[1]}};

Params<Q16> variant(int k) { return mht::test::param_variant(k); }

// Equal sets encode to equal records (param_codec.hpp: every field, in table order).
bool same_params(const Params<Q16>& a, const Params<Q16>& b) {
    uint8_t ea[storage::kParamPayloadBytes];
    uint8_t eb[storage::kParamPayloadBytes];
    storage::encode_params(a, ea);
    storage::encode_params(b, eb);
    return std::memcmp(ea, eb, sizeof ea) == 0;
}

TEST(FtfeContract, ParamStoreSavesAndLoadsAcrossAReboot) {
    std::vector<uint8_t> image;
    {
        FakeFtfe f;
        Params<Q16> out = default_params<Q16>();
        EXPECT_EQ(storage::load_params(f.device(), kParamLayout, out).outcome,
                  storage::ParamLoadOutcome::Defaults);
        // Appended in sector 0's slots, then sector 1 erased and written at slot 0.
        constexpr int kSaves = static_cast<int>(storage::kParamSlotsPerSector) + 1;
        for (int k = 0; k < kSaves; ++k) {
            const storage::ParamSaveReport s =
                storage::save_params(f.device(), kParamLayout, variant(k));
            ASSERT_TRUE(s.ok()) << k;
            EXPECT_EQ(s.sector, k < kSaves - 1 ? 0 : 1);
            EXPECT_EQ(s.erased, k == kSaves - 1);
        }
        EXPECT_EQ(f.launches().size(),
                  kSaves * (storage::record_operation_count(storage::kParamPayloadBytes) - 1) + 1);
        for (const test::FtfeLaunch& l : f.launches()) {
            const uint32_t sector = (l.address - kStorageBase) / kSectorBytes;
            ASSERT_TRUE(sector == kParamSectors[0] || sector == kParamSectors[1]) << l.address;
        }
        image = f.image();
    }
    FakeFtfe rebooted(image);
    Params<Q16> out = default_params<Q16>();
    const storage::ParamLoadReport r = storage::load_params(rebooted.device(), kParamLayout, out);
    EXPECT_EQ(r.outcome, storage::ParamLoadOutcome::Newest);
    EXPECT_EQ(r.sector, 1);
    EXPECT_EQ(r.slot, 0u);
    EXPECT_TRUE(same_params(out, variant(static_cast<int>(storage::kParamSlotsPerSector))));
    EXPECT_FALSE(same_params(out, variant(1)));
}

TEST(FtfeContract, KeyRecordAndBootEpochSaveAndLoad) {
    security::SipHashKey key{};
    for (uint8_t i = 0; i < security::kSipHashKeyBytes; ++i)
        key.bytes[i] = static_cast<uint8_t>(0xA0 + i);
    std::vector<uint8_t> image;
    {
        FakeFtfe f;
        security::SipHashKey loaded{};
        EXPECT_EQ(security::load_key(f.device(), kKeySector, loaded), security::KeyStatus::Absent);
        ASSERT_EQ(security::provision_key(f.device(), kKeySector, key, {}),
                  security::ProvisionResult::Written);
        EXPECT_EQ(security::provision_key(f.device(), kKeySector, key, {}),
                  security::ProvisionResult::RefusedKeyPresent);
        // Provisioning binds the first epoch to the key (key_provisioning.hpp).
        const security::BootEpochResult e = security::bind_epoch_to_key(
            f.device(), kEpochSectors, security::key_fingerprint(key));
        ASSERT_TRUE(e.ok());
        EXPECT_EQ(e.epoch, 1u);
        image = f.image();
    }
    for (uint32_t boot = 2; boot <= 3; ++boot) {
        FakeFtfe f(image);
        security::SipHashKey loaded{};
        ASSERT_EQ(security::load_key(f.device(), kKeySector, loaded), security::KeyStatus::Present);
        EXPECT_EQ(std::memcmp(loaded.bytes, key.bytes, sizeof key.bytes), 0);
        const security::BootEpochResult e = security::advance_boot_epoch(
            f.device(), kEpochSectors, {true, security::key_fingerprint(loaded)});
        ASSERT_TRUE(e.ok());
        EXPECT_EQ(e.epoch, boot);
        image = f.image();
    }
    // The key record is where ftfe_flash.hpp says: device sector 0 = 0xFB000.
    EXPECT_NE(image[0], 0xFF);
}

// A power cut at every command of the save after `prior` saves from blank (the FTFE model
// cuts an erase either before it starts or once it is done, a program after 0..8 bytes).
void power_cut_every_command_of_a_save(int prior, bool erases) {
    std::vector<uint8_t> before;
    {
        FakeFtfe f;
        for (int k = 1; k <= prior; ++k) {
            ASSERT_TRUE(storage::save_params(f.device(), kParamLayout, variant(k)).ok());
        }
        before = f.image();
    }
    const Params<Q16> old_set = variant(prior);
    const Params<Q16> new_set = variant(prior + 1);
    const uint32_t phrases = storage::record_operation_count(storage::kParamPayloadBytes) - 1;
    const uint32_t ops = phrases + (erases ? 1u : 0u);
    int cuts = 0;
    int loaded_old = 0;
    int loaded_new = 0;
    for (uint32_t op = 0; op < ops; ++op) {
        const bool erase = erases && op == 0;
        const uint32_t steps = erase ? 2 : kPhraseBytes + 1;  // erase: none / all; 0..8 bytes
        for (uint32_t p = 0; p < steps; ++p) {
            std::vector<uint8_t> after_cut;
            {
                FakeFtfe f(before);
                f.cut_command = op;
                f.cut_progress = p;
                EXPECT_FALSE(storage::save_params(f.device(), kParamLayout, new_set).ok());
                ASSERT_TRUE(f.power_lost());
                ASSERT_EQ(f.launches().size(), op + 1) << "the save stops at the cut";
                after_cut = f.image();
            }
            FakeFtfe rebooted(after_cut);
            Params<Q16> out = variant(-1);
            const storage::ParamLoadReport r =
                storage::load_params(rebooted.device(), kParamLayout, out);
            ASSERT_EQ(r.outcome, storage::ParamLoadOutcome::Newest) << op << " " << p;
            const bool is_old = same_params(out, old_set);
            const bool is_new = same_params(out, new_set);
            EXPECT_TRUE(is_old || is_new) << "op " << op << " progress " << p;
            // Until the commit phrase is whole, the old set is in force; once it is, the new.
            if (op + 1 < ops || p < kPhraseBytes) {
                EXPECT_TRUE(is_old) << op << " " << p;
            }
            if (op + 1 == ops && p == kPhraseBytes) {
                EXPECT_TRUE(is_new);
            }
            loaded_old += is_old ? 1 : 0;
            loaded_new += is_new ? 1 : 0;
            ++cuts;
            // And the retry after the reboot succeeds.
            ASSERT_TRUE(storage::save_params(rebooted.device(), kParamLayout, new_set).ok());
            ASSERT_EQ(storage::load_params(rebooted.device(), kParamLayout, out).outcome,
                      storage::ParamLoadOutcome::Newest);
            EXPECT_TRUE(same_params(out, new_set));
        }
    }
    std::printf("FTFE power cuts (%s): %d, old set %d, new set %d\n",
                erases ? "save erasing the other sector" : "appending save", cuts, loaded_old,
                loaded_new);
    EXPECT_EQ(cuts, static_cast<int>((erases ? 2 : 0) + phrases * (kPhraseBytes + 1)));
    EXPECT_EQ(loaded_new, 1);
    EXPECT_EQ(loaded_old, cuts - 1);
}

TEST(FtfeContract, PowerCutAtEveryCommandOfAnAppendingSaveLoadsTheOldOrTheNewSet) {
    power_cut_every_command_of_a_save(2, false);
}

TEST(FtfeContract, PowerCutAtEveryCommandOfAnErasingSaveLoadsTheOldOrTheNewSet) {
    power_cut_every_command_of_a_save(static_cast<int>(storage::kParamSlotsPerSector), true);
}

TEST(FtfeContract, PowerCutWhileProvisioningLeavesNoKeyOrTheWholeKey) {
    security::SipHashKey key{};
    for (uint8_t i = 0; i < security::kSipHashKeyBytes; ++i)
        key.bytes[i] = static_cast<uint8_t>(3 * i + 1);
    const uint32_t ops = storage::record_operation_count(security::kKeyPayloadBytes);
    int present = 0;
    for (uint32_t op = 0; op < ops; ++op) {
        for (uint32_t p = 0; p <= kPhraseBytes; ++p) {
            std::vector<uint8_t> after_cut;
            {
                FakeFtfe f;
                f.cut_command = op;
                f.cut_progress = p;
                EXPECT_EQ(security::provision_key(f.device(), kKeySector, key, {}),
                          security::ProvisionResult::FlashError);
                after_cut = f.image();
            }
            FakeFtfe rebooted(after_cut);
            security::SipHashKey loaded{};
            const security::KeyStatus s = security::load_key(rebooted.device(), kKeySector, loaded);
            if (s == security::KeyStatus::Present) {
                EXPECT_EQ(std::memcmp(loaded.bytes, key.bytes, sizeof key.bytes), 0);
                EXPECT_TRUE(op + 1 == ops && p == kPhraseBytes) << op << " " << p;
                ++present;
                continue;
            }
            // A torn key counts as none only with the strap (issue 18 item 9); a cut before
            // anything was programmed leaves the sector blank (or torn-erased: blank to a read).
            const bool strap_needed = s == security::KeyStatus::Corrupt;
            if (strap_needed) {
                EXPECT_EQ(security::provision_key(rebooted.device(), kKeySector, key, {}),
                          security::ProvisionResult::RefusedCorruptKey);
            }
            ASSERT_EQ(security::provision_key(rebooted.device(), kKeySector, key, {strap_needed}),
                      security::ProvisionResult::Written)
                << op << " " << p;
            ASSERT_EQ(security::load_key(rebooted.device(), kKeySector, loaded),
                      security::KeyStatus::Present);
        }
    }
    EXPECT_EQ(present, 1);
}

}  // namespace
}  // namespace mht::k64f
