#include "firmware/security/boot_epoch.hpp"

#include "firmware/storage/record.hpp"

namespace mht::security {

namespace {

storage::RecordLogLayout epoch_log(const uint32_t (&log_sector)[2]) {
    return storage::RecordLogLayout{{log_sector[0], log_sector[1]}, kEpochSlotBytes, kEpochMagic,
                                    kEpochFormatUnbound, kEpochFormatVersion};
}

uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

// The newest record's key: format 1 names none (read as bound to any key).
bool newest_bound_to(const storage::FlashDevice& flash, const storage::RecordLogLayout& l,
                     const storage::RecordLogScan& scan, uint32_t fingerprint) {
    if (scan.newest.version == kEpochFormatUnbound) return true;
    storage::RecordHeader h{};
    uint8_t payload[kEpochPayloadBytes] = {};
    const storage::RecordStatus s = storage::read_record_at(
        flash, storage::log_slot_address(l, scan.newest_sector, scan.newest_slot), kEpochMagic,
        kEpochFormatVersion, kEpochFormatVersion, h, payload, kEpochPayloadBytes);
    return s == storage::RecordStatus::Valid && h.length == kEpochPayloadBytes &&
           get_u32(payload) == fingerprint;
}

BootEpochResult commit_next(const storage::FlashDevice& flash, const storage::RecordLogLayout& l,
                            const storage::RecordLogScan& scan, uint32_t fingerprint) {
    storage::RecordHeader next;
    next.magic = kEpochMagic;
    next.version = kEpochFormatVersion;
    next.length = static_cast<uint16_t>(kEpochPayloadBytes);
    // Past the newest readable epoch and past every slot that might have held a newer one.
    next.sequence = (scan.found ? scan.newest.sequence : 0u) + 1u + scan.unreadable;
    const uint8_t payload[kEpochPayloadBytes] = {
        static_cast<uint8_t>(fingerprint), static_cast<uint8_t>(fingerprint >> 8),
        static_cast<uint8_t>(fingerprint >> 16), static_cast<uint8_t>(fingerprint >> 24)};
    const storage::RecordLogAppend a = storage::append_to_record_log(flash, l, scan, next, payload);
    BootEpochResult r;
    r.flash = a.flash;
    r.erased = a.erased;
    r.status = a.flash == storage::FlashResult::Ok ? EpochStatus::Committed : EpochStatus::FlashError;
    r.epoch = r.ok() ? next.sequence : 0u;
    return r;
}

BootEpochResult log_read_failed() {
    BootEpochResult r;
    r.status = EpochStatus::FlashError;
    r.flash = storage::FlashResult::DeviceError;
    return r;
}

}  // namespace

BootEpochResult advance_boot_epoch(const storage::FlashDevice& flash,
                                   const uint32_t (&log_sector)[2], const EpochKey& key) {
    const storage::RecordLogLayout l = epoch_log(log_sector);
    const storage::RecordLogScan scan = storage::scan_record_log(flash, l);
    if (scan.read_error) return log_read_failed();
    if (key.present && (!scan.found || !newest_bound_to(flash, l, scan, key.fingerprint))) {
        BootEpochResult r;
        r.status = EpochStatus::NoBoundEpoch;
        return r;
    }
    return commit_next(flash, l, scan, key.present ? key.fingerprint : kNoKeyFingerprint);
}

BootEpochResult bind_epoch_to_key(const storage::FlashDevice& flash,
                                  const uint32_t (&log_sector)[2], uint32_t fingerprint) {
    const storage::RecordLogLayout l = epoch_log(log_sector);
    const storage::RecordLogScan scan = storage::scan_record_log(flash, l);
    if (scan.read_error) return log_read_failed();
    return commit_next(flash, l, scan, fingerprint);
}

}  // namespace mht::security
