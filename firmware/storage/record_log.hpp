// Records appended one after another in two sectors, so a sector is erased only when it is
// full (flash wear: the FTFE guarantees ~10^4 erase cycles per sector; one erase per write
// wears a sector out after 10^4 writes, a log after 10^4 x slots_per_sector / ... of them).
//
// Layout: each sector is an array of fixed-size slots (slot_bytes, a multiple of the phrase),
// slot i at i x slot_bytes; a slot holds one record (record.hpp) at its start or is erased.
// Within a sector slots are written in order, so the used slots come first.
//
// Scan: every slot of both sectors is classified erased (all 0xFF), valid (a committed
// record of this kind with a right CRC) or unreadable (anything else: a write torn by a
// power cut, or cells that changed since). The newest record is the valid one with the
// latest sequence (wrap-safe). An unreadable slot may have held a record newer than it, so
// the owner can step past it (`unreadable`).
// Append: into the home sector - the newest record's, or the one the owner names (the
// parameter store: the sector of the record in force, which may be older than a rejected
// newest one) - at the first erased slot after its last used one; when that sector is full,
// the other sector is erased, blank-checked and written at slot 0. The home sector stays
// untouched until the new record is committed, so a power cut at any point leaves its
// records readable.
//
// Wear: a sector is erased once per slots_per_sector appends into it, i.e. the log erases
// once per slots_per_sector records (a record per erase before the log).
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"
#include "firmware/storage/record.hpp"

namespace mht::storage {

struct RecordLogLayout {
    uint32_t sector[2];
    uint32_t slot_bytes;  // multiple of kPhraseBytes, >= the largest record of this kind
    uint32_t magic;
    uint16_t oldest_version;
    uint16_t newest_version;
    constexpr uint32_t slots_per_sector() const { return kSectorBytes / slot_bytes; }
};

struct RecordLogScan {
    bool found = false;       // a valid record exists
    int newest_sector = -1;   // 0/1 (index into layout.sector) when found
    uint32_t newest_slot = 0;
    RecordHeader newest{};
    uint32_t unreadable = 0;  // slots neither erased nor valid, both sectors
    uint32_t used[2] = {0, 0};  // per sector: slots up to and including the last non-erased one
    bool read_error = false;
};

constexpr uint32_t log_slot_address(const RecordLogLayout& l, int sector, uint32_t slot) {
    return sector_address(l.sector[sector]) + slot * l.slot_bytes;
}

RecordLogScan scan_record_log(const FlashDevice& flash, const RecordLogLayout& layout);

// What the scan saw in each slot that is not erased, in scan order (sector 0 slot 0 first):
// `status` is Valid for a committed, CRC-correct record of this kind that fits its slot
// (`header` then holds its header), else why not (a record longer than its slot: BadLength).
struct RecordLogVisitor {
    void* context;
    void (*visit)(void* context, int sector, uint32_t slot, RecordStatus status,
                  const RecordHeader& header);
};

RecordLogScan scan_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                              const RecordLogVisitor& visitor);

struct RecordLogAppend {
    FlashResult flash = FlashResult::Ok;
    int sector = -1;
    uint32_t slot = 0;
    bool erased = false;  // the write needed a sector erase
};

// Appends `header`/`payload` after `scan` (the log's state just read), home = the newest
// record's sector.
RecordLogAppend append_to_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                                     const RecordLogScan& scan, const RecordHeader& header,
                                     const uint8_t* payload);

// The same with the home sector named (0/1; -1: none to keep, the first sector with room).
RecordLogAppend append_to_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                                     const RecordLogScan& scan, int home_sector,
                                     const RecordHeader& header, const uint8_t* payload);

}  // namespace mht::storage
