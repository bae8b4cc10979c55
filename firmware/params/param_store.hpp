// Parameters that survive power loss: Params<Q16> (param_codec.hpp) in the two-bank record
// store of firmware/storage/bank_store.hpp, which handles the bytes. Here: what a record means
// and which ones are usable.
//
// Load: of the banks whose record is committed, CRC-correct, of a format this firmware reads
//   (1 or 2) and whose every field passes the normal parameter validation, the newer one. None:
//   the defaults, and FaultFamily::ParameterStore.
// Save: always format 2, into the bank not holding the newest valid set, with sequence + 1.
//
// The banks alternate, so each save costs one sector erase; at 10^5 FTFE erase cycles per
// sector that is 2x10^5 saves. Saves happen on operator request, not from the control step
// (an erase stalls flash reads for up to ~100 ms on the K64F).
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/params/param_validation.hpp"
#include "firmware/params/params.hpp"
#include "firmware/storage/bank_store.hpp"
#include "firmware/storage/flash.hpp"
#include "firmware/storage/record.hpp"

namespace mht::storage {

inline constexpr uint32_t kParamMagic = 0x5052484Du;  // "MHRP" little-endian

using ParamStoreLayout = BankLayout;

struct BankState {
    RecordStatus record = RecordStatus::Blank;
    ParamStatus params{};  // validation of the decoded set (meaningful when record is Valid)
    uint32_t sequence = 0;
    uint16_t version = 0;  // the record's format (kParamFormatPositional or kParamFormatVersion)
    constexpr bool usable() const { return record == RecordStatus::Valid && params.ok(); }
};

enum class ParamLoadOutcome : uint8_t {
    Newest = 0,    // the newest committed record was valid and is in force
    Older = 1,     // the newest committed record failed validation; the other bank is in force
    Defaults = 2,  // no usable bank: defaults in force, fault ParameterStore
};

struct ParamLoadReport {
    ParamLoadOutcome outcome = ParamLoadOutcome::Defaults;
    int bank = -1;         // bank in force, -1 for defaults
    uint32_t sequence = 0; // its sequence
    BankState banks[2]{};
    FaultCode fault = fault_code(FaultFamily::None);
    // Both banks blank (a board never saved): defaults and the fault all the same, but the
    // app may treat a virgin board differently from a corrupted one.
    bool blank = false;
    // A bank holds a committed record (marker written) that failed its CRC or validation, or
    // could not be read: corruption. Blank, torn (never committed) or foreign sectors are a
    // board that never completed a save.
    bool corrupt() const {
        for (const BankState& b : banks) {
            if (b.record == RecordStatus::BadCrc || b.record == RecordStatus::ReadError ||
                (b.record == RecordStatus::Valid && !b.params.ok())) {
                return true;
            }
        }
        return false;
    }
};

// Loads the set in force into `out` (defaults when none is usable).
ParamLoadReport load_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            Params<Q16>& out);

struct ParamSaveReport {
    FlashResult flash = FlashResult::Ok;
    ParamStatus params{};  // an invalid set is refused before flash is touched
    int bank = -1;
    uint32_t sequence = 0;
    constexpr bool ok() const { return flash == FlashResult::Ok && params.ok(); }
};

ParamSaveReport save_params(const FlashDevice& flash, const ParamStoreLayout& layout,
                            const Params<Q16>& params);

}  // namespace mht::storage
