#include "firmware/storage/record_log.hpp"

namespace mht::storage {

namespace {

enum class Slot : uint8_t { Erased, Valid, Unreadable, ReadError };

struct SlotRead {
    Slot kind = Slot::Erased;
    RecordStatus status = RecordStatus::Blank;
};

SlotRead read_slot(const FlashDevice& flash, const RecordLogLayout& l, uint32_t address,
                   RecordHeader& header) {
    bool erased = true;
    uint8_t chunk[kPhraseBytes];
    for (uint32_t off = 0; off < l.slot_bytes && erased; off += kPhraseBytes) {
        if (flash_read(flash, address + off, chunk, kPhraseBytes) != FlashResult::Ok) {
            return {Slot::ReadError, RecordStatus::ReadError};
        }
        for (uint8_t b : chunk) erased = erased && b == kErasedByte;
    }
    if (erased) return {Slot::Erased, RecordStatus::Blank};
    uint8_t none[1];
    RecordStatus s = read_record_at(flash, address, l.magic, l.oldest_version, l.newest_version,
                                    header, none, 0);
    if (s == RecordStatus::ReadError) return {Slot::ReadError, s};
    // A record longer than its slot would overlap the next one: not of this log.
    if (s == RecordStatus::Valid && record_bytes(header.length) > l.slot_bytes) {
        s = RecordStatus::BadLength;
    }
    return {s == RecordStatus::Valid ? Slot::Valid : Slot::Unreadable, s};
}

void visit_nothing(void*, int, uint32_t, RecordStatus, const RecordHeader&) {}

}  // namespace

RecordLogScan scan_record_log(const FlashDevice& flash, const RecordLogLayout& layout) {
    return scan_record_log(flash, layout, RecordLogVisitor{nullptr, visit_nothing});
}

RecordLogScan scan_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                              const RecordLogVisitor& visitor) {
    RecordLogScan scan;
    for (int s = 0; s < 2; ++s) {
        for (uint32_t i = 0; i < layout.slots_per_sector(); ++i) {
            RecordHeader h{};
            const SlotRead slot = read_slot(flash, layout, log_slot_address(layout, s, i), h);
            if (slot.kind == Slot::Erased) continue;
            visitor.visit(visitor.context, s, i, slot.status, h);
            switch (slot.kind) {
                case Slot::Erased:
                    continue;
                case Slot::ReadError:
                    scan.read_error = true;
                    break;
                case Slot::Unreadable:
                    ++scan.unreadable;
                    break;
                case Slot::Valid:
                    if (!scan.found || sequence_newer(h.sequence, scan.newest.sequence)) {
                        scan.found = true;
                        scan.newest_sector = s;
                        scan.newest_slot = i;
                        scan.newest = h;
                    }
                    break;
            }
            scan.used[s] = i + 1;
        }
    }
    return scan;
}

RecordLogAppend append_to_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                                     const RecordLogScan& scan, const RecordHeader& header,
                                     const uint8_t* payload) {
    return append_to_record_log(flash, layout, scan, scan.found ? scan.newest_sector : -1, header,
                                payload);
}

RecordLogAppend append_to_record_log(const FlashDevice& flash, const RecordLogLayout& layout,
                                     const RecordLogScan& scan, int home_sector,
                                     const RecordHeader& header, const uint8_t* payload) {
    RecordLogAppend a;
    if (record_bytes(header.length) > layout.slot_bytes) {
        a.flash = FlashResult::OutOfRange;
        return a;
    }
    const uint32_t slots = layout.slots_per_sector();
    const bool keep = home_sector == 0 || home_sector == 1;
    if (keep) {
        a.sector = home_sector;
    } else {
        a.sector = scan.used[0] < slots ? 0 : (scan.used[1] < slots ? 1 : 0);
    }
    if (scan.used[a.sector] < slots) {
        a.slot = scan.used[a.sector];
        a.flash = append_record(flash, log_slot_address(layout, a.sector, a.slot), header, payload);
        return a;
    }
    // Full: start the other sector (with nothing to keep and both full, sector 0 again).
    if (keep) a.sector = 1 - a.sector;
    a.slot = 0;
    a.erased = true;
    a.flash = write_record(flash, layout.sector[a.sector], header, payload);
    return a;
}

}  // namespace mht::storage
