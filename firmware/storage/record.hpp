// One committed record in one flash sector: the unit both the parameter banks and the key
// record are stored in.
//
// Layout (little-endian, every part phrase-aligned, sector base = offset 0):
//   0   magic     u32   what the record is (kParamMagic, kKeyMagic, kEpochMagic)
//   4   sequence  u32   bank sequence number (key record: 0)
//   8   version   u16   payload format version
//   10  length    u16   payload bytes
//   12  reserved  u32   0
//   16  payload   `length` bytes, padded with 0xFF to a whole phrase
//   P   crc32     u32   CRC-32 of bytes 0..15 and the `length` payload bytes
//   P+4 commit    u32   kRecordCommitMarker
// with P = 16 + length rounded up to 8.
//
// Write order: erase, blank check, header, payload, then the commit phrase last. Until the
// commit phrase is fully programmed the record reads as not committed (the marker or the CRC
// is wrong), so a write torn anywhere - mid-erase, mid-phrase, between phrases - is detected:
// for a torn record to pass it would need the marker and the CRC both right by chance
// (2^-64 for arbitrary bits).
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"

namespace mht::storage {

// a is a later sequence number than b (serial-number arithmetic, RFC 1982 style).
constexpr bool sequence_newer(uint32_t a, uint32_t b) {
    return static_cast<int32_t>(a - b) > 0;
}

inline constexpr uint32_t kRecordHeaderBytes = 16;
inline constexpr uint32_t kRecordCommitBytes = kPhraseBytes;
inline constexpr uint32_t kRecordCommitMarker = 0x5AFEC0DEu;
inline constexpr uint32_t kRecordMaxPayload = kSectorBytes - kRecordHeaderBytes - kRecordCommitBytes;

struct RecordHeader {
    uint32_t magic = 0;
    uint32_t sequence = 0;
    uint16_t version = 0;
    uint16_t length = 0;
};

enum class RecordStatus : uint8_t {
    Valid = 0,
    Blank = 1,         // header reads erased (0xFF): nothing was ever written since the erase
    BadMagic = 2,      // not this kind of record (or torn/garbage)
    BadVersion = 3,    // a payload format this firmware does not read
    BadLength = 4,     // length beyond the sector
    NotCommitted = 5,  // commit marker missing: the write was torn
    BadCrc = 6,        // committed but the bytes do not match the CRC
    ReadError = 7,     // the flash read failed
};

constexpr uint32_t round_up_to_phrase(uint32_t n) {
    return (n + kPhraseBytes - 1u) / kPhraseBytes * kPhraseBytes;
}

// Offset of the commit phrase for a payload of `length` bytes.
constexpr uint32_t record_commit_offset(uint32_t length) {
    return kRecordHeaderBytes + round_up_to_phrase(length);
}

// Number of flash operations write_record performs: 1 erase + phrase programs.
constexpr uint32_t record_operation_count(uint32_t length) {
    return 1u + (record_commit_offset(length) + kRecordCommitBytes) / kPhraseBytes;
}

// Erases `sector` and writes the record; reads it back before returning Ok. A flash error
// stops the write where it happened (the record then reads as not committed).
FlashResult write_record(const FlashDevice& flash, uint32_t sector, const RecordHeader& header,
                         const uint8_t* payload);

// Reads and checks the record in `sector`, of a payload version in [oldest_version,
// newest_version] (a reader that still reads older formats). On Valid, `header` holds its header
// and the first min(length, capacity) payload bytes are in `payload` (the CRC covers all).
RecordStatus read_record(const FlashDevice& flash, uint32_t sector, uint32_t magic,
                         uint16_t oldest_version, uint16_t newest_version, RecordHeader& header,
                         uint8_t* payload, uint32_t capacity);

// The same for exactly one version.
inline RecordStatus read_record(const FlashDevice& flash, uint32_t sector, uint32_t magic,
                                uint16_t version, RecordHeader& header, uint8_t* payload,
                                uint32_t capacity) {
    return read_record(flash, sector, magic, version, version, header, payload, capacity);
}

}  // namespace mht::storage
