// The boot sequence of authenticated commands, for a board with flash (the K64F, mht_fw_host
// --flash): load the key record, commit the next boot epoch, and key the CAN I/O's command
// gate - before the first frame is received, so no command is ever checked against a stale
// epoch. KeyProvision frames then write into the same key sector (key_provisioning.hpp).
//
// Outcomes: key present and epoch committed -> Ready; no valid key -> NoKey (every
// authenticated command refused until provisioned; ESTOP works); epoch not committed (flash
// failure, or no epoch bound to the key: boot_epoch.hpp) -> NoEpoch if a key is present,
// else NoKey, and nothing is authenticated this boot. A board that refuses the development
// key (ProvisioningCondition) finding it in flash boots as NoKey.
#pragma once

#include <cstdint>

#include "firmware/app/can_io.hpp"
#include "firmware/security/boot_epoch.hpp"
#include "firmware/security/key_record.hpp"
#include "firmware/storage/flash.hpp"

namespace mht {

struct CommandAuthStore {
    storage::FlashDevice flash;
    uint32_t key_sector;
    uint32_t epoch_sectors[2];  // the two banks of the boot epoch
};

struct CommandAuthBoot {
    security::KeyStatus key = security::KeyStatus::Absent;
    security::BootEpochResult epoch{};
    uint32_t fingerprint = 0;              // the key's, when key == Present
    bool development_key_refused = false;  // present, but the public key on a board refusing it
};

CommandAuthBoot boot_command_auth(CanIo& io, const CommandAuthStore& store,
                                  security::ProvisioningCondition condition);

}  // namespace mht
