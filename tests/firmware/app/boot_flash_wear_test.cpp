// Flash wear of a board's boot (issue 18 item 11): every boot of a board with flash loads the
// key record, commits the next boot epoch and loads the parameter set (App::boot through
// boot_command_auth and CanIo::boot_param_store). A fault-reset loop reboots the board every
// few hundred ms, so whatever one boot erases is multiplied by ~10^4 an hour.
//
// Requirement taken (as for the epoch log alone, tests/firmware/security/boot_epoch_test.cpp):
// the storage window outlives 10^6 boots (30 a day for 90 years, or four days of a reset loop at
// 3 boots/s) within the FTFE's guaranteed 10^4 erase cycles per sector: <= 0.01 erases per
// sector per boot, <= 10 per sector over 1000 boots. Loading the key or the parameters must
// erase nothing at all. (An erase at every boot: 500 per epoch sector.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "firmware/app/can_io.hpp"
#include "firmware/app/command_auth_boot.hpp"
#include "firmware/params/param_store.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/security/key_record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"
#include "tests/firmware/app/control_step_rig.hpp"

namespace {

using namespace mht;

// The board's storage window (firmware/app/app.cpp): key, two epoch sectors, two parameter sectors.
constexpr uint32_t kSectors = 5;
constexpr uint32_t kKeySector = 0;
constexpr uint32_t kParamSectors[2] = {3, 4};
constexpr storage::ParamStoreLayout kParamLayout{{kParamSectors[0], kParamSectors[1]}};
constexpr uint32_t kBoots = 1000;
constexpr uint32_t kMaxEpochErases = 10;  // 0.01 per boot (above)

constexpr security::SipHashKey kKey{{0x77, 0x65, 0x61, 0x72, 0x2D, 0x74, 0x65, 0x73, 0x74, 0x2D,
                                     0x6B, 0x65, 0x79, 0x2D, 0x30, 0x31}};

TEST(BootFlashWear, AThousandBootsOfAKeyedBoardWithSavedParametersEraseAlmostNothing) {
    const std::string path = testing::TempDir() + "mht_boot_wear_" + std::to_string(::getpid()) + ".bin";
    std::remove(path.c_str());
    sim::FlashEmulator emu(path, kSectors);
    const CommandAuthStore store{emu.device(), kKeySector, {1, 2}};
    ASSERT_EQ(security::provision_key(emu.device(), kKeySector, kKey, {}),
              security::ProvisionResult::Written);
    ASSERT_TRUE(security::bind_epoch_to_key(emu.device(), store.epoch_sectors,
                                            security::key_fingerprint(kKey))
                    .ok());
    Params<Q16> saved = default_params<Q16>();
    saved.lf.kp_x = Q16::from_double(saved.lf.kp_x.to_double() + 0.25);
    ASSERT_TRUE(storage::save_params(emu.device(), kParamLayout, saved).ok());
    uint32_t before[kSectors];
    for (uint32_t s = 0; s < kSectors; ++s) before[s] = emu.erase_cycles(s);

    uint32_t last_epoch = 0;
    for (uint32_t boot = 1; boot <= kBoots; ++boot) {
        CanIo io;
        test::Rig<Q16> rig;
        const CommandAuthBoot auth = boot_command_auth(io, store, {});
        ASSERT_TRUE(auth.epoch.ok()) << "boot " << boot;
        ASSERT_TRUE(storage::sequence_newer(auth.epoch.epoch, last_epoch)) << "boot " << boot;
        last_epoch = auth.epoch.epoch;
        ASSERT_EQ(io.auth_state(), can::AuthState::Ready);
        const storage::ParamLoadReport p = io.boot_param_store(emu.device(), kParamLayout, rig.step);
        ASSERT_EQ(p.outcome, storage::ParamLoadOutcome::Newest) << "boot " << boot;
        ASSERT_EQ(rig.step.params().lf.kp_x, saved.lf.kp_x);
    }
    uint32_t erases[kSectors];
    for (uint32_t s = 0; s < kSectors; ++s) erases[s] = emu.erase_cycles(s) - before[s];
    std::printf("erases over %u boots: key %u, epoch %u + %u, parameters %u + %u\n", kBoots,
                erases[0], erases[1], erases[2], erases[3], erases[4]);
    EXPECT_EQ(erases[kKeySector], 0u);
    EXPECT_LE(erases[1], kMaxEpochErases);
    EXPECT_LE(erases[2], kMaxEpochErases);
    EXPECT_EQ(erases[kParamSectors[0]], 0u);
    EXPECT_EQ(erases[kParamSectors[1]], 0u);
    std::remove(path.c_str());
}

}  // namespace
