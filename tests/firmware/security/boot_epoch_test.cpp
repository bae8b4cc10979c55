// The boot epoch: new at every boot, and never handed out twice, whatever a power cut does.
#include <gtest/gtest.h>
#include <unistd.h>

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

class BootEpoch : public testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_epoch_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
    }
    void TearDown() override { std::remove(path_.c_str()); }
    std::string path_;
};

TEST_F(BootEpoch, EachBootGetsTheNextNumberAcrossReopens) {
    for (uint32_t boot = 1; boot <= 6; ++boot) {
        sim::FlashEmulator emu(path_, kSectors);  // a reboot: the file reopened
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.epoch, boot);
    }
}

TEST_F(BootEpoch, APowerCutAnywhereNeverReusesAnEpochHandedOut) {
    const uint32_t ops = storage::record_operation_count(0);
    std::vector<uint8_t> state;
    uint32_t handed_out = 0;  // the highest epoch a completed boot used
    {
        sim::FlashEmulator emu(path_, kSectors);
        state = emu.image();
    }
    int cuts = 0;
    for (int boot = 0; boot < 4; ++boot) {
        for (sim::TornBits torn : {sim::TornBits::Physical, sim::TornBits::Arbitrary}) {
            for (uint32_t op = 0; op < ops; ++op) {
                const uint32_t steps = op == 0 ? sim::kEraseCutSteps : sim::kProgramCutSteps;
                for (uint32_t p = 0; p < steps; ++p) {
                    {
                        sim::FlashEmulator emu(path_, kSectors);
                        emu.load_image(state);
                        emu.arm_power_cut(emu.operations() + op, p, torn, 1000u * op + p);
                        ASSERT_FALSE(advance_boot_epoch(emu.device(), kBanks).ok());
                    }
                    sim::FlashEmulator rebooted(path_, kSectors);
                    const BootEpochResult r = advance_boot_epoch(rebooted.device(), kBanks);
                    ASSERT_TRUE(r.ok());
                    EXPECT_GT(r.epoch, handed_out) << "boot " << boot << " op " << op << " p " << p;
                    EXPECT_LE(r.epoch, handed_out + 2);  // at most the cut boot's number wasted
                    ++cuts;
                }
            }
        }
        sim::FlashEmulator emu(path_, kSectors);
        emu.load_image(state);
        const BootEpochResult r = advance_boot_epoch(emu.device(), kBanks);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r.epoch, handed_out + 1);
        handed_out = r.epoch;
        state = emu.image();
    }
    std::printf("boot epoch cut points: %d\n", cuts);
    EXPECT_EQ(cuts, static_cast<int>(4 * 2 * (sim::kEraseCutSteps + (ops - 1) * sim::kProgramCutSteps)));
}

}  // namespace
}  // namespace mht::security
