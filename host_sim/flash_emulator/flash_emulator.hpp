// A file-backed emulator of the K64F program flash (FTFE) behind the firmware's FlashDevice
// contract (firmware/storage/flash.hpp): 4 KiB sectors, 8-byte phrases, a phrase programmed
// once between erases (a second program is refused with NotErased), programming only clears
// bits, erase sets a sector to 0xFF. Every change is written through to the file at once, so
// what the file holds after a simulated power cut is what the cells would hold, and a reboot
// is opening the file again.
//
// Power cuts: arm_power_cut(n, progress) interrupts the n-th erase/program operation (counted
// from 0 since construction) part way, then refuses every later operation with PowerLost:
//   program, progress p in 0..8: bytes [0, p) programmed, byte p torn, the rest untouched
//     (p = 8: all programmed, the controller never reported completion);
//   erase, progress p in 0..4: p = 0 nothing changed, 1..3 torn cells, 4 erased but unreported.
// A torn cell is either Physical (each bit the operation would flip is flipped or not, at
// random: partial charge) or Arbitrary (any value at all), from a seeded generator.
//
// Wear: erase_cycles(sector) counts the erases started on each sector since construction
// (a torn one too: it stressed the cells all the same), what the FTFE's endurance figure
// (10^4 cycles per sector guaranteed) is counted in.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "firmware/storage/flash.hpp"

namespace mht::sim {

enum class TornBits : uint8_t { Physical, Arbitrary };

inline constexpr uint32_t kProgramCutSteps = storage::kPhraseBytes + 1;  // progress 0..8
inline constexpr uint32_t kEraseCutSteps = 5;                            // progress 0..4

class FlashEmulator {
public:
    // Opens `path` (created erased when missing or of another size) as `sector_count` sectors.
    FlashEmulator(std::string path, uint32_t sector_count);
    ~FlashEmulator();
    FlashEmulator(const FlashEmulator&) = delete;
    FlashEmulator& operator=(const FlashEmulator&) = delete;

    // The firmware-facing interface; valid while this object lives.
    storage::FlashDevice device();

    void arm_power_cut(uint64_t operation, uint32_t progress, TornBits torn, uint64_t seed);
    bool power_lost() const { return power_lost_; }
    uint64_t operations() const { return operations_; }  // erase + program calls so far
    uint32_t size_bytes() const { return static_cast<uint32_t>(image_.size()); }
    const std::vector<uint8_t>& image() const { return image_; }
    uint32_t erase_cycles(uint32_t sector) const {
        return sector < erase_cycles_.size() ? erase_cycles_[sector] : 0u;
    }

    storage::FlashResult erase_sector(uint32_t sector);
    storage::FlashResult program_phrase(uint32_t address, const uint8_t* phrase);
    storage::FlashResult read(uint32_t address, uint8_t* out, uint32_t n) const;

    // Overwrites the whole file and image (test set-up, e.g. restoring a snapshot).
    void load_image(const std::vector<uint8_t>& image);

private:
    bool cut_now(uint32_t& progress);  // counts the operation; true when it is the cut one
    uint8_t torn_cell(uint8_t before, uint8_t target);
    void write_through(uint32_t offset, uint32_t n);

    std::string path_;
    int fd_ = -1;
    std::vector<uint8_t> image_;
    std::vector<uint32_t> erase_cycles_;
    uint64_t operations_ = 0;
    bool armed_ = false;
    bool power_lost_ = false;
    uint64_t cut_operation_ = 0;
    uint32_t cut_progress_ = 0;
    TornBits torn_ = TornBits::Physical;
    std::mt19937_64 rng_{0};
};

}  // namespace mht::sim
