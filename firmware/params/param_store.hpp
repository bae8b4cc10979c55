// Parameters that survive power loss: Params<Q16> (param_codec.hpp) in a record log over two
// flash sectors (firmware/storage/record_log.hpp), which handles the bytes. Here: what a
// record means and which ones are usable.
//
// Layout: each of the two sectors is kParamSlotsPerSector slots of kParamSlotBytes; a slot
// holds one record (firmware/storage/record.hpp framing, magic "MHRP") at its start or is
// erased. A record of the two-bank store (firmware before the log: one record at each sector's
// base) is slot 0 of its sector, so a board keeps its saved set across the update.
//
// Load: of the slots holding a committed, CRC-correct record of a format this firmware reads
//   (1 or 2) whose every field passes the normal parameter validation, the newest (wrap-safe
//   sequence). A corrupt or rejected newest record falls back to the one before it, in the
//   same sector or in the other. None: the defaults, and FaultFamily::ParameterStore.
// Save: always format 2, sequence past every committed record, appended into the sector of the
//   set in force after its last used slot; when that sector is full, the other sector is
//   erased and written at slot 0. The set in force is never touched, so a save torn at any
//   point (mid-erase, mid-phrase) leaves it loadable.
//
// Wear: a sector is erased once per kParamSlotsPerSector saves into it, so once per
// 2 x kParamSlotsPerSector = 8 saves (the two banks: once per 2). At the FTFE's guaranteed 10^4
// cycles per sector: 8 x 10^4 saves (before: 2 x 10^4). Saves happen on operator request, not
// from the control step (an erase stalls flash reads for up to ~115 ms on the K64F); a save
// that appends erases nothing and programs ~90 phrases.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"
#include "firmware/storage/flash.hpp"
#include "firmware/storage/record.hpp"

namespace mht::storage {

inline constexpr uint32_t kParamMagic = 0x5052484Du;  // "MHRP" little-endian
// Part of the on-flash format: a firmware with another slot size reads older logs wrongly.
// 1 KiB holds a format-2 record of up to (1024 - 24) / 6 = 166 parameters.
inline constexpr uint32_t kParamSlotBytes = 1024;
inline constexpr uint32_t kParamSlotsPerSector = kSectorBytes / kParamSlotBytes;

struct ParamStoreLayout {
    uint32_t sector[2];
};

enum class ParamLoadOutcome : uint8_t {
    Newest = 0,    // the newest committed record was valid and is in force
    Older = 1,     // a newer committed record failed validation; an older one is in force
    Defaults = 2,  // no usable record: defaults in force, fault ParameterStore
};

struct ParamLoadReport {
    ParamLoadOutcome outcome = ParamLoadOutcome::Defaults;
    int sector = -1;        // the set in force: index into layout.sector, -1 for defaults
    uint32_t slot = 0;      // and its slot there
    uint32_t sequence = 0;  // its sequence
    uint16_t version = 0;   // its format (kParamFormatPositional or kParamFormatVersion)
    uint32_t records = 0;   // committed, CRC-correct records of a format this firmware reads
    // Of them, newer than the set in force (all of them when none is usable), failing decode
    // or validation: records are decoded newest first, up to the first that passes.
    uint32_t rejected = 0;
    ParamStatus rejection{};  // the newest rejected record's verdict
    uint32_t bad_crc = 0;   // committed records (marker written) whose bytes fail their CRC
    uint32_t torn = 0;      // other written slots: a save cut short, or not a parameter record
    bool read_error = false;
    FaultCode fault = fault_code(FaultFamily::None);
    // No slot of either sector written (a board never saved): defaults and the fault all the
    // same, but the app may treat a virgin board differently from a corrupted one.
    bool blank = false;
    // A committed record failed its CRC or validation, or flash could not be read:
    // corruption. Torn (never committed) or foreign slots are saves that never completed.
    constexpr bool corrupt() const { return bad_crc > 0 || rejected > 0 || read_error; }
};

// Loads the set in force into `out` (defaults when none is usable).
ParamLoadReport load_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            Params<Q16>& out);

struct ParamSaveReport {
    FlashResult flash = FlashResult::Ok;
    ParamStatus params{};  // an invalid set is refused before flash is touched
    int sector = -1;       // where it was written: index into layout.sector
    uint32_t slot = 0;
    uint32_t sequence = 0;
    bool erased = false;   // the save needed a sector erase
    constexpr bool ok() const { return flash == FlashResult::Ok && params.ok(); }
};

ParamSaveReport save_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            const Params<Q16>& params);

}  // namespace mht::storage
