#include "firmware/app/command_auth_boot.hpp"

namespace mht {

CommandAuthBoot boot_command_auth(CanIo& io, const CommandAuthStore& store,
                                  security::ProvisioningCondition condition) {
    CommandAuthBoot boot;
    security::SipHashKey key{};
    boot.key = security::load_key(store.flash, store.key_sector, key);
    boot.fingerprint = boot.key == security::KeyStatus::Present ? security::key_fingerprint(key) : 0u;
    // A board that refuses the public development key does not use it, even from flash.
    const bool usable = boot.key == security::KeyStatus::Present &&
                        !(condition.refuse_development_key &&
                          boot.fingerprint == security::kDevelopmentKeyFingerprint);
    boot.development_key_refused = boot.key == security::KeyStatus::Present && !usable;
    // The epoch is bound to the key: with a key, only an epoch log naming it advances.
    boot.epoch = security::advance_boot_epoch(store.flash, store.epoch_sectors,
                                              security::EpochKey{usable, boot.fingerprint});
    const uint32_t epoch = boot.epoch.ok() ? boot.epoch.epoch : 0;
    if (usable) {
        io.set_auth_key(key, epoch);
    } else {
        io.set_auth_epoch(epoch);
    }
    io.attach_key_store(store.flash, store.key_sector, store.epoch_sectors, condition);
    return boot;
}

}  // namespace mht
