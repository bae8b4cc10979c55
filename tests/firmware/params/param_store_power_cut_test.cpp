// Power cut at every step of a parameter save: during the erase, when the save needs one (5
// levels of completion), and at every byte of every phrase program (a phrase cut after 0..8
// bytes, the byte at the cut torn), with torn cells either physically plausible (some of the
// flipping bits landed) or arbitrary. After each cut the flash file is reopened (a reboot) and
// loaded: the set in force must be exactly the old one or exactly the new one. A retry of the
// save must then succeed after the torn slot. Exhaustive over enough saves in a row from blank
// flash to fill both sectors of the record log and come back to the first (appends into a
// sector, and the two saves that erase the other one), and across the sequence-number wrap.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "firmware/params/param_fields.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/params/param_codec.hpp"
#include "firmware/params/param_store.hpp"
#include "firmware/storage/record.hpp"
#include "host_sim/flash_emulator/flash_emulator.hpp"

namespace mht::storage {
namespace {

using sim::FlashEmulator;
using sim::TornBits;

constexpr ParamStoreLayout kLayout{{0, 1}};
constexpr uint32_t kSectors = 2;

bool same_params(const Params<Q16>& a, const Params<Q16>& b) {
    for (int i = 0; i < kParamFieldCount<Q16>; ++i) {
        if (kParamFields<Q16>[i].get(a) != kParamFields<Q16>[i].get(b)) return false;
    }
    return true;
}

// Distinct valid sets; many fields change so a mix of two sets would be visible.
Params<Q16> variant(int k) {
    Params<Q16> p = default_params<Q16>();
    const char* names[] = {"lf.kp_x", "lf.kd_y", "pid.hip.kp", "pid.wheel.ki", "stop.max_accel",
                           "imu.time_constant", "enh.k_track", "timeout.leader"};
    for (int i = 0; i < 8; ++i) {
        const ParamStatus s = set_param(p, names[i], Q16::from_double(0.5 + 0.125 * k + 0.03 * i));
        EXPECT_TRUE(s.ok()) << names[i];
    }
    return p;
}

struct Tally {
    int cut_points = 0;
    int loaded_old = 0;
    int loaded_new = 0;
    int wrong = 0;
    int erasing_saves = 0;  // saves that erased the other sector (the rest appended)
};

class PowerCut : public testing::Test {
protected:
    void SetUp() override {
        path_ = testing::TempDir() + "mht_power_cut_" + std::to_string(::getpid()) + ".bin";
        std::remove(path_.c_str());
    }
    void TearDown() override { std::remove(path_.c_str()); }

    // Whether save(new_set) from `before` starts with a sector erase (an uncut save, thrown away).
    bool save_erases(const std::vector<uint8_t>& before, const Params<Q16>& new_set) {
        FlashEmulator emu(path_, kSectors);
        emu.load_image(before);
        const ParamSaveReport s = save_params(emu.device(), kLayout, new_set);
        EXPECT_TRUE(s.ok());
        return s.erased;
    }

    // Cuts save(new_set) at every point, starting each time from `before` (whose load gives
    // old_set, or the defaults when old_is_defaults).
    void cut_everywhere(const std::vector<uint8_t>& before, const Params<Q16>& old_set,
                        bool old_is_defaults, const Params<Q16>& new_set, Tally& t) {
        const bool erases = save_erases(before, new_set);
        const uint32_t ops = record_operation_count(kParamPayloadBytes) - (erases ? 0u : 1u);
        if (erases) ++t.erasing_saves;
        for (TornBits torn : {TornBits::Physical, TornBits::Arbitrary}) {
            for (uint32_t op = 0; op < ops; ++op) {
                const uint32_t steps =
                    erases && op == 0 ? sim::kEraseCutSteps : sim::kProgramCutSteps;
                for (uint32_t progress = 0; progress < steps; ++progress) {
                    cut_once(before, old_set, old_is_defaults, new_set, ops - 1, op, progress,
                             torn, t);
                }
            }
        }
    }

    void cut_once(const std::vector<uint8_t>& before, const Params<Q16>& old_set,
                  bool old_is_defaults, const Params<Q16>& new_set, uint32_t last_op,
                  uint32_t op, uint32_t progress, TornBits torn, Tally& t) {
        ++t.cut_points;
        {
            FlashEmulator emu(path_, kSectors);
            emu.load_image(before);
            const uint64_t seed = (uint64_t{op} << 16) ^ (uint64_t{progress} << 8) ^
                                  static_cast<uint64_t>(t.cut_points) * 0x9E3779B97F4A7C15ull;
            emu.arm_power_cut(emu.operations() + op, progress, torn, seed);
            const ParamSaveReport s = save_params(emu.device(), kLayout, new_set);
            ASSERT_EQ(s.flash, FlashResult::PowerLost) << "op " << op << " progress " << progress;
        }
        FlashEmulator rebooted(path_, kSectors);
        Params<Q16> loaded = variant(-1);
        const ParamLoadReport r = load_params(rebooted.device(), kLayout, loaded);
        const bool is_new = r.outcome == ParamLoadOutcome::Newest && same_params(loaded, new_set);
        const bool is_old = old_is_defaults
                                ? r.outcome == ParamLoadOutcome::Defaults &&
                                      same_params(loaded, default_params<Q16>())
                                : r.outcome == ParamLoadOutcome::Newest && same_params(loaded, old_set);
        if (is_new) ++t.loaded_new;
        if (is_old) ++t.loaded_old;
        if (!is_new && !is_old) {
            ++t.wrong;
            ADD_FAILURE() << "neither old nor new after a cut at op " << op << " progress "
                          << progress << " torn " << static_cast<int>(torn);
        }
        // Before the commit phrase starts the new record cannot be in force; once it is fully
        // programmed it must be.
        if (op < last_op) EXPECT_TRUE(is_old) << "op " << op << " progress " << progress;
        if (op == last_op && progress == kPhraseBytes) EXPECT_TRUE(is_new);

        // The retry after the reboot writes over whatever the cut left and takes effect.
        const ParamSaveReport retry = save_params(rebooted.device(), kLayout, new_set);
        ASSERT_TRUE(retry.ok()) << "retry after op " << op << " progress " << progress;
        Params<Q16> after = default_params<Q16>();
        load_params(rebooted.device(), kLayout, after);
        EXPECT_TRUE(same_params(after, new_set));
    }

    // Runs saves of variant(first) .. variant(first + count - 1), each cut everywhere, each
    // then completed cleanly to give the next one's starting state.
    Tally run_chain(const std::vector<uint8_t>& start, const Params<Q16>& start_set,
                    bool start_is_defaults, int first, int count) {
        Tally t;
        std::vector<uint8_t> state = start;
        Params<Q16> old_set = start_set;
        bool old_is_defaults = start_is_defaults;
        for (int k = first; k < first + count; ++k) {
            const Params<Q16> new_set = variant(k);
            cut_everywhere(state, old_set, old_is_defaults, new_set, t);
            FlashEmulator emu(path_, kSectors);
            emu.load_image(state);
            EXPECT_TRUE(save_params(emu.device(), kLayout, new_set).ok());
            state = emu.image();
            old_set = new_set;
            old_is_defaults = false;
        }
        return t;
    }

    std::string path_;
};

void report(const Tally& t) {
    std::printf("cut points %d (%d erasing saves): old set %d, new set %d, neither %d\n",
                t.cut_points, t.erasing_saves, t.loaded_old, t.loaded_new, t.wrong);
}

TEST_F(PowerCut, EveryCutOfTenSavesFromBlankLoadsOldOrNew) {
    const std::vector<uint8_t> blank(size_t{kSectors} * kSectorBytes, kErasedByte);
    constexpr int kSaves = 2 * static_cast<int>(kParamSlotsPerSector) + 2;
    const Tally t = run_chain(blank, default_params<Q16>(), true, 0, kSaves);
    report(t);
    // Saves 5 and 9 move into the other sector (erase it); the rest append (blank flash needs
    // no erase).
    EXPECT_EQ(t.erasing_saves, 2);
    const uint32_t per_append =
        2 * (record_operation_count(kParamPayloadBytes) - 1) * sim::kProgramCutSteps;
    EXPECT_EQ(t.cut_points, static_cast<int>(kSaves * per_append + 2 * 2 * sim::kEraseCutSteps));
    EXPECT_EQ(t.wrong, 0);
    EXPECT_GT(t.loaded_new, 0);
    EXPECT_GT(t.loaded_old, t.loaded_new);
}

TEST_F(PowerCut, EveryCutAcrossTheSequenceWrapLoadsOldOrNew) {
    // Sector 0 holds sequence 0xFFFFFFFE, sector 1 0xFFFFFFFF (each at slot 0, as the two-bank
    // store left them): the next saves are numbered 0 and 1, appended into sector 1.
    std::vector<uint8_t> state;
    {
        FlashEmulator emu(path_, kSectors);
        uint8_t payload[kParamPayloadBytes];
        RecordHeader h;
        h.magic = kParamMagic;
        h.version = kParamFormatVersion;
        h.length = static_cast<uint16_t>(kParamPayloadBytes);
        encode_params(variant(20), payload);
        h.sequence = 0xFFFFFFFEu;
        ASSERT_EQ(write_record(emu.device(), 0, h, payload), FlashResult::Ok);
        encode_params(variant(21), payload);
        h.sequence = 0xFFFFFFFFu;
        ASSERT_EQ(write_record(emu.device(), 1, h, payload), FlashResult::Ok);
        state = emu.image();
    }
    const Tally t = run_chain(state, variant(21), false, 22, 2);
    report(t);
    EXPECT_GT(t.cut_points, 0);
    EXPECT_EQ(t.wrong, 0);
}

}  // namespace
}  // namespace mht::storage
