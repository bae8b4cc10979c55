#include "firmware/storage/record.hpp"

#include "firmware/storage/crc32.hpp"

namespace mht::storage {

namespace {

void put_u32(uint8_t* p, uint32_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
    p[2] = static_cast<uint8_t>(v >> 16);
    p[3] = static_cast<uint8_t>(v >> 24);
}
void put_u16(uint8_t* p, uint16_t v) {
    p[0] = static_cast<uint8_t>(v);
    p[1] = static_cast<uint8_t>(v >> 8);
}
uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}
uint16_t get_u16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }

void encode_header(const RecordHeader& h, uint8_t (&out)[kRecordHeaderBytes]) {
    put_u32(&out[0], h.magic);
    put_u32(&out[4], h.sequence);
    put_u16(&out[8], h.version);
    put_u16(&out[10], h.length);
    put_u32(&out[12], 0u);
}

bool all_erased(const uint8_t* p, uint32_t n) {
    for (uint32_t i = 0; i < n; ++i) {
        if (p[i] != kErasedByte) return false;
    }
    return true;
}

// FTFE's "read 1s section" in software: a sector whose erase did not finish must not be
// programmed (and must not be mistaken for an erased one).
FlashResult blank_check(const FlashDevice& flash, uint32_t sector) {
    uint8_t chunk[64];
    for (uint32_t off = 0; off < kSectorBytes; off += sizeof chunk) {
        const FlashResult r = flash_read(flash, sector_address(sector) + off, chunk, sizeof chunk);
        if (r != FlashResult::Ok) return r;
        if (!all_erased(chunk, sizeof chunk)) return FlashResult::DeviceError;
    }
    return FlashResult::Ok;
}

}  // namespace

FlashResult write_record(const FlashDevice& flash, uint32_t sector, const RecordHeader& header,
                         const uint8_t* payload) {
    if (header.length > kRecordMaxPayload) return FlashResult::OutOfRange;
    FlashResult r = flash_erase(flash, sector);
    if (r != FlashResult::Ok) return r;
    r = blank_check(flash, sector);
    if (r != FlashResult::Ok) return r;

    const uint32_t base = sector_address(sector);
    uint8_t head[kRecordHeaderBytes];
    encode_header(header, head);
    for (uint32_t off = 0; off < kRecordHeaderBytes; off += kPhraseBytes) {
        r = flash_program(flash, base + off, &head[off]);
        if (r != FlashResult::Ok) return r;
    }
    for (uint32_t off = 0; off < header.length; off += kPhraseBytes) {
        uint8_t phrase[kPhraseBytes];
        for (uint32_t i = 0; i < kPhraseBytes; ++i) {
            phrase[i] = off + i < header.length ? payload[off + i] : kErasedByte;
        }
        r = flash_program(flash, base + kRecordHeaderBytes + off, phrase);
        if (r != FlashResult::Ok) return r;
    }
    uint32_t crc = crc32_update(kCrc32Init, head, kRecordHeaderBytes);
    crc = crc32_finish(crc32_update(crc, payload, header.length));
    uint8_t commit[kRecordCommitBytes];
    put_u32(&commit[0], crc);
    put_u32(&commit[4], kRecordCommitMarker);
    r = flash_program(flash, base + record_commit_offset(header.length), commit);
    if (r != FlashResult::Ok) return r;

    // Read back through the same checks a boot applies (and a CRC over what the cells hold).
    RecordHeader back{};
    uint8_t none[1];
    const RecordStatus s = read_record(flash, sector, header.magic, header.version, back, none, 0);
    return s == RecordStatus::Valid && back.sequence == header.sequence ? FlashResult::Ok
                                                                         : FlashResult::DeviceError;
}

RecordStatus read_record(const FlashDevice& flash, uint32_t sector, uint32_t magic,
                         uint16_t oldest_version, uint16_t newest_version, RecordHeader& header,
                         uint8_t* payload, uint32_t capacity) {
    const uint32_t base = sector_address(sector);
    uint8_t head[kRecordHeaderBytes];
    if (flash_read(flash, base, head, kRecordHeaderBytes) != FlashResult::Ok) {
        return RecordStatus::ReadError;
    }
    if (all_erased(head, kRecordHeaderBytes)) return RecordStatus::Blank;
    RecordHeader h{};
    h.magic = get_u32(&head[0]);
    h.sequence = get_u32(&head[4]);
    h.version = get_u16(&head[8]);
    h.length = get_u16(&head[10]);
    if (h.magic != magic) return RecordStatus::BadMagic;
    if (h.version < oldest_version || h.version > newest_version) return RecordStatus::BadVersion;
    if (h.length > kRecordMaxPayload) return RecordStatus::BadLength;

    uint8_t commit[kRecordCommitBytes];
    if (flash_read(flash, base + record_commit_offset(h.length), commit, kRecordCommitBytes) !=
        FlashResult::Ok) {
        return RecordStatus::ReadError;
    }
    if (get_u32(&commit[4]) != kRecordCommitMarker) return RecordStatus::NotCommitted;

    // Stream the payload through the CRC in chunks, keeping the first `capacity` bytes.
    uint32_t crc = crc32_update(kCrc32Init, head, kRecordHeaderBytes);
    uint8_t chunk[64];
    for (uint32_t off = 0; off < h.length; off += sizeof chunk) {
        const uint32_t n = h.length - off < sizeof chunk ? h.length - off : uint32_t{sizeof chunk};
        if (flash_read(flash, base + kRecordHeaderBytes + off, chunk, n) != FlashResult::Ok) {
            return RecordStatus::ReadError;
        }
        crc = crc32_update(crc, chunk, n);
        for (uint32_t i = 0; i < n && off + i < capacity; ++i) payload[off + i] = chunk[i];
    }
    if (crc32_finish(crc) != get_u32(&commit[0])) return RecordStatus::BadCrc;
    header = h;
    return RecordStatus::Valid;
}

}  // namespace mht::storage
