#include "firmware/security/boot_epoch.hpp"

#include "firmware/storage/bank_store.hpp"
#include "firmware/storage/record.hpp"

namespace mht::security {

BootEpochResult advance_boot_epoch(const storage::FlashDevice& flash,
                                   const uint32_t (&bank_sector)[2]) {
    bool valid[2] = {false, false};
    uint32_t epoch[2] = {0, 0};
    for (int b = 0; b < 2; ++b) {
        storage::RecordHeader h{};
        uint8_t none[1];
        valid[b] = storage::read_record(flash, bank_sector[b], kEpochMagic, kEpochFormatVersion, h,
                                        none, 0) == storage::RecordStatus::Valid;
        epoch[b] = h.sequence;
    }
    int newest = -1;
    if (valid[0] && valid[1]) {
        newest = storage::sequence_newer(epoch[1], epoch[0]) ? 1 : 0;
    } else if (valid[0] || valid[1]) {
        newest = valid[0] ? 0 : 1;
    }
    storage::RecordHeader next;
    next.magic = kEpochMagic;
    next.version = kEpochFormatVersion;
    next.length = 0;
    next.sequence = newest < 0 ? 1u : epoch[newest] + 1u;
    const int target = newest < 0 ? 0 : 1 - newest;
    const uint8_t no_payload[1] = {0};
    BootEpochResult r;
    r.flash = storage::write_record(flash, bank_sector[target], next, no_payload);
    r.epoch = r.ok() ? next.sequence : 0u;
    return r;
}

}  // namespace mht::security
