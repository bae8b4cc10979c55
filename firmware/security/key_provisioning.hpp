// The provisioning-mode command: a 16-byte key over CAN in three KeyProvision frames
// (ID kKeyProvisionId, proposed; DLC 8), byte 0 the part number:
//   part 0: key bytes 0..6      part 1: key bytes 7..13
//   part 2: key bytes 14..15, then the key's fingerprint u32 LE (key_record.hpp)
// Parts must come in order; a part out of order starts over. When part 2 arrives and the
// fingerprint matches the assembled key (a lost or garbled frame gives a wrong key, which the
// fingerprint catches), provision_key() writes it - subject to its rule (key_record.hpp): only
// on a blank key sector, or with the PROVISION strap set at reset; and one write per boot.
// The frames carry no MAC: on a robot that already has a key they can do nothing without
// physical access. With the boot-epoch log attached, a written key is given the next epoch
// bound to it (boot_epoch.hpp bind_epoch_to_key), which epoch() returns (0: none committed).
#pragma once

#include <cstdint>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_record.hpp"
#include "firmware/storage/flash.hpp"

namespace mht::security {

inline constexpr uint32_t kKeyProvisionId = can::can_id::KeyProvision;  // tools/can/messages.py

enum class ProvisioningStep : uint8_t {
    NotMine,        // not a KeyProvision frame
    PartAccepted,   // waiting for the next part
    BadFrame,       // wrong DLC or part out of order: started over
    BadFingerprint, // assembled key does not match its fingerprint: nothing written
    Done,           // provision_key() was called: see result()
};

class KeyProvisioning {
public:
    KeyProvisioning(const storage::FlashDevice& flash, uint32_t key_sector,
                    ProvisioningCondition condition)
        : flash_(flash), sector_(key_sector), condition_(condition) {}
    KeyProvisioning(const storage::FlashDevice& flash, uint32_t key_sector,
                    const uint32_t (&epoch_sectors)[2], ProvisioningCondition condition)
        : flash_(flash), sector_(key_sector), condition_(condition), has_epoch_log_(true),
          epoch_sectors_{epoch_sectors[0], epoch_sectors[1]} {}

    ProvisioningStep on_frame(const can::CanFrame& frame);
    ProvisionResult result() const { return result_; }
    // The key just written (valid after Done with result Written), for the authenticator.
    const SipHashKey& key() const { return key_; }
    // The epoch committed for the key just written (0 when none: no log, or a flash error).
    uint32_t epoch() const { return epoch_; }

    // The three frames a provisioning tool sends for `key`.
    static void make_frames(const SipHashKey& key, can::CanFrame (&frames)[3]);

private:
    storage::FlashDevice flash_;
    uint32_t sector_;
    ProvisioningCondition condition_;
    bool has_epoch_log_ = false;
    uint32_t epoch_sectors_[2] = {0, 0};
    bool written_ = false;  // one key per boot
    uint32_t epoch_ = 0;
    uint8_t next_part_ = 0;
    SipHashKey key_{};
    ProvisionResult result_ = ProvisionResult::FlashError;
};

}  // namespace mht::security
