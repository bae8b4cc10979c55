// Two banks (two flash sectors), each holding at most one committed record (record.hpp) of one
// kind: the newest record its owner accepts is the one in force, and a save writes the other
// bank. Bytes only: what the payload means, and whether it is acceptable, is the owner's
// (the parameter store, firmware/params/param_store.hpp, decodes and validates it).
//
// Save: erase and write the bank that does NOT hold the newest accepted record, with a sequence
//   after every committed record in either bank. The newest accepted record is never touched,
//   so a save torn at any point leaves it loadable.
// Load: of the banks whose record is committed, CRC-correct and accepted, the one with the newer
//   sequence (wrap-safe: a is newer than b when int32(a - b) > 0).
#pragma once

#include <cstdint>

#include "firmware/storage/flash.hpp"
#include "firmware/storage/record.hpp"

namespace mht::storage {

struct BankLayout {
    uint32_t bank_sector[2];
};

// The owner's verdict on a committed, CRC-correct record: `payload` holds the first
// `available` = min(length, capacity) of its `length` bytes.
struct PayloadCheck {
    void* context;
    bool (*accept)(void* context, int bank, uint16_t version, const uint8_t* payload,
                   uint32_t available, uint32_t length);
};

struct BankRead {
    RecordStatus record = RecordStatus::Blank;
    uint32_t sequence = 0;
    uint16_t version = 0;
    bool accepted = false;  // meaningful when record is Valid
    constexpr bool usable() const { return record == RecordStatus::Valid && accepted; }
};

struct BankPair {
    BankRead banks[2]{};
    int newest = -1;  // the usable bank with the newer sequence, -1 when neither is usable
};

// Reads both banks; records of a version in [oldest_version, newest_version] are read into
// `buffer` (capacity bytes) and handed to `check`, bank 0 first.
BankPair read_banks(const FlashDevice& flash, const BankLayout& layout, uint32_t magic,
                    uint16_t oldest_version, uint16_t newest_version, uint8_t* buffer,
                    uint32_t capacity, const PayloadCheck& check);

struct BankWrite {
    FlashResult flash = FlashResult::Ok;
    int bank = -1;
    uint32_t sequence = 0;
};

// Writes one record into the bank that does not hold `pair.newest`.
BankWrite write_next_bank(const FlashDevice& flash, const BankLayout& layout, const BankPair& pair,
                          uint32_t magic, uint16_t version, const uint8_t* payload,
                          uint16_t length);

}  // namespace mht::storage
