// Flash wear of the parameter store (issue 18 item 11): the FTFE guarantees ~10^4 erase cycles
// per program-flash sector (K64 datasheet, nvmcycp minimum), so a store that erases a sector
// at every save wears its two sectors out after 2 x 10^4 saves.
//
// Requirement taken: the store outlives 5 x 10^4 saves (10 years of ~14 saves a day, a tuning
// campaign's pace) within the guaranteed 10^4 cycles, i.e. <= 0.2 erases per sector per save:
// <= 200 per sector over 1000 saves. (One erase per save, alternating banks: 500.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_store.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::storage {
#include "tests/firmware/params/param_variants.hpp"

namespace {

constexpr uint32_t kSectors = 4;  // the store's two, and one either side that must stay untouched
constexpr uint32_t kStore[2] = {1, 2};
constexpr ParamStoreLayout kLayout{{kStore[0], kStore[1]}};
constexpr uint32_t kSaves = 1000;
constexpr uint32_t kMaxErasesPerSector = 200;  // 0.2 per save (above)

bool same_params(const Params<Q16>& a, const Params<Q16>& b) {
    for (int i = 0; i < kParamFieldCount<Q16>; ++i) {
        if (kParamFields<Q16>[i].get(a) != kParamFields<Q16>[i].get(b)) return false;
    }
    return true;
}

TEST(ParamStoreWear, AThousandSavesEraseEachSectorAtMostTwoHundredTimes) {
    const std::string path = testing::TempDir() + "mht_param_wear_" + std::to_string(::getpid()) + ".bin";
    std::remove(path.c_str());
    sim::FlashEmulator emu(path, kSectors);
    for (uint32_t save = 1; save <= kSaves; ++save) {
        const Params<Q16> set = mht::test::param_variant(static_cast<int>(save % 8));
        const ParamSaveReport s = save_params(emu.device(), kLayout, set);
        ASSERT_TRUE(s.ok()) << "save " << save;
        ASSERT_EQ(s.sequence, save);
        Params<Q16> loaded = default_params<Q16>();
        const ParamLoadReport r = load_params(emu.device(), kLayout, loaded);
        ASSERT_EQ(r.outcome, ParamLoadOutcome::Newest) << "save " << save;
        ASSERT_EQ(r.sequence, save);
        ASSERT_TRUE(same_params(loaded, set)) << "save " << save;
    }
    const uint32_t a = emu.erase_cycles(kStore[0]);
    const uint32_t b = emu.erase_cycles(kStore[1]);
    std::printf("erases over %u parameter saves: sector %u: %u, sector %u: %u "
                "(at 10^4 cycles: %.0f saves)\n",
                kSaves, kStore[0], a, kStore[1], b,
                1e4 * kSaves / static_cast<double>(a > b ? a : b));
    EXPECT_LE(a, kMaxErasesPerSector);
    EXPECT_LE(b, kMaxErasesPerSector);
    EXPECT_EQ(emu.erase_cycles(0), 0u);
    EXPECT_EQ(emu.erase_cycles(3), 0u);
    std::remove(path.c_str());
}

}  // namespace
}  // namespace mht::storage
