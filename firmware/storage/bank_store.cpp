#include "firmware/storage/bank_store.hpp"

namespace mht::storage {

BankPair read_banks(const FlashDevice& flash, const BankLayout& layout, uint32_t magic,
                    uint16_t oldest_version, uint16_t newest_version, uint8_t* buffer,
                    uint32_t capacity, const PayloadCheck& check) {
    BankPair pair;
    for (int b = 0; b < 2; ++b) {
        BankRead& s = pair.banks[b];
        RecordHeader header{};
        s.record = read_record(flash, layout.bank_sector[b], magic, oldest_version, newest_version,
                               header, buffer, capacity);
        if (s.record != RecordStatus::Valid) continue;
        s.sequence = header.sequence;
        s.version = header.version;
        const uint32_t available = header.length < capacity ? header.length : capacity;
        s.accepted = check.accept(check.context, b, header.version, buffer, available, header.length);
    }
    if (pair.banks[0].usable() && pair.banks[1].usable()) {
        pair.newest = sequence_newer(pair.banks[1].sequence, pair.banks[0].sequence) ? 1 : 0;
    } else if (pair.banks[0].usable()) {
        pair.newest = 0;
    } else if (pair.banks[1].usable()) {
        pair.newest = 1;
    }
    return pair;
}

BankWrite write_next_bank(const FlashDevice& flash, const BankLayout& layout, const BankPair& pair,
                          uint32_t magic, uint16_t version, const uint8_t* payload,
                          uint16_t length) {
    // Sequence continues from the newest usable record; a committed-but-rejected record with a
    // later number is stepped over too, so the new record is unambiguously the newest.
    uint32_t sequence = pair.newest < 0 ? 0u : pair.banks[pair.newest].sequence;
    for (const BankRead& b : pair.banks) {
        if (b.record == RecordStatus::Valid && sequence_newer(b.sequence, sequence)) {
            sequence = b.sequence;
        }
    }
    BankWrite w;
    w.bank = pair.newest < 0 ? 0 : 1 - pair.newest;
    w.sequence = sequence + 1u;
    RecordHeader header;
    header.magic = magic;
    header.sequence = w.sequence;
    header.version = version;
    header.length = length;
    w.flash = write_record(flash, layout.bank_sector[w.bank], header, payload);
    return w;
}

}  // namespace mht::storage
