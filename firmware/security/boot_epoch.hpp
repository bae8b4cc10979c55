// The boot epoch: a number that is new at every boot, so the command MAC (command_mac.hpp)
// differs between boots and frames recorded in one boot cannot be replayed in a later one,
// when the verifier's memory of the last accepted counter has started over.
//
// Kept in a record log over two sectors (firmware/storage/record_log.hpp): each boot appends
// one 32-byte record (sequence = the epoch, payload = the fingerprint of the key it is bound
// to, key_record.hpp), so a sector is erased once per 128 boots, not at every boot. The
// epoch is handed out only once its record is committed and read back:
//   - a power cut before the commit leaves the previous epoch in force (that boot
//     authenticated nothing); a cut after it wastes one number;
//   - an unreadable slot (torn write, or a committed record whose cells changed since) may
//     have held an epoch newer than the newest readable one: the next epoch steps past one
//     number per unreadable slot, so a corrupt newest record never lets an old epoch back;
//   - bound to the key: with a key present, the newest readable record must name that key's
//     fingerprint, or the boot fails closed (NoBoundEpoch: nothing is authenticated) - an
//     epoch log that was erased, or written for another key, never restarts the numbering
//     under this key. Provisioning a key appends the next epoch bound to it (bind_epoch_to_key).
// Format 1 (before the binding: one record per sector, no payload) is read as bound to
// whatever key is present, so a provisioned robot keeps working after the update.
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"
#include "firmware/storage/record_log.hpp"

namespace mht::security {

inline constexpr uint32_t kEpochMagic = 0x4552484Du;  // "MHRE" little-endian
inline constexpr uint16_t kEpochFormatUnbound = 1;     // no payload (read only)
inline constexpr uint16_t kEpochFormatVersion = 2;     // payload: key fingerprint u32 LE
inline constexpr uint32_t kEpochPayloadBytes = 4;
inline constexpr uint32_t kEpochSlotBytes = 32;  // storage::record_bytes(4)
inline constexpr uint32_t kNoKeyFingerprint = 0;  // an epoch of a boot with no key

enum class EpochStatus : uint8_t {
    Committed = 0,
    FlashError = 1,    // the record could not be written (or the log not read)
    NoBoundEpoch = 2,  // a key is present but no readable epoch is bound to it
};

struct BootEpochResult {
    EpochStatus status = EpochStatus::Committed;
    storage::FlashResult flash = storage::FlashResult::Ok;
    uint32_t epoch = 0;  // meaningful only when ok()
    bool erased = false;  // this boot's record needed a sector erase
    constexpr bool ok() const { return status == EpochStatus::Committed; }
};

// What the epoch is bound to: the loaded key's fingerprint, or no key.
struct EpochKey {
    bool present = false;
    uint32_t fingerprint = kNoKeyFingerprint;
};

// Commits and returns the next epoch (1 on a blank log). On failure the caller must not
// authenticate commands this boot (leave CommandAuthenticator without a key).
BootEpochResult advance_boot_epoch(const storage::FlashDevice& flash,
                                   const uint32_t (&log_sector)[2], const EpochKey& key);

// After a key was provisioned: commits the next epoch bound to `fingerprint` (whatever the
// log held: a key change never restarts the numbering).
BootEpochResult bind_epoch_to_key(const storage::FlashDevice& flash,
                                  const uint32_t (&log_sector)[2], uint32_t fingerprint);

}  // namespace mht::security
