#include "firmware/security/key_provisioning.hpp"

namespace mht::security {

namespace {
constexpr uint32_t kPartBytes = 7;
}

ProvisioningStep KeyProvisioning::on_frame(const can::CanFrame& frame) {
    if (frame.id != kKeyProvisionId) return ProvisioningStep::NotMine;
    if (frame.dlc != 8 || frame.data[0] != next_part_) {
        next_part_ = 0;
        return ProvisioningStep::BadFrame;
    }
    const uint32_t first = uint32_t{next_part_} * kPartBytes;
    for (uint32_t i = 0; i < kPartBytes && first + i < kSipHashKeyBytes; ++i) {
        key_.bytes[first + i] = frame.data[1 + i];
    }
    if (next_part_ < 2) {
        ++next_part_;
        return ProvisioningStep::PartAccepted;
    }
    next_part_ = 0;
    const uint32_t fp = uint32_t{frame.data[3]} | (uint32_t{frame.data[4]} << 8) |
                        (uint32_t{frame.data[5]} << 16) | (uint32_t{frame.data[6]} << 24);
    if (fp != key_fingerprint(key_)) return ProvisioningStep::BadFingerprint;
    if (written_) {
        result_ = ProvisionResult::RefusedOncePerBoot;
        return ProvisioningStep::Done;
    }
    result_ = provision_key(flash_, sector_, key_, condition_);
    if (result_ == ProvisionResult::Written) {
        written_ = true;
        if (has_epoch_log_) {
            const BootEpochResult e = bind_epoch_to_key(flash_, epoch_sectors_, fp);
            epoch_ = e.ok() ? e.epoch : 0u;
        }
    }
    return ProvisioningStep::Done;
}

void KeyProvisioning::make_frames(const SipHashKey& key, can::CanFrame (&frames)[3]) {
    for (uint8_t part = 0; part < 3; ++part) {
        can::CanFrame& f = frames[part];
        f = can::CanFrame{};
        f.id = kKeyProvisionId;
        f.dlc = 8;
        f.data[0] = part;
        const uint32_t first = uint32_t{part} * kPartBytes;
        for (uint32_t i = 0; i < kPartBytes && first + i < kSipHashKeyBytes; ++i) {
            f.data[1 + i] = key.bytes[first + i];
        }
    }
    const uint32_t fp = key_fingerprint(key);
    for (uint32_t i = 0; i < 4; ++i) frames[2].data[3 + i] = static_cast<uint8_t>(fp >> (8u * i));
}

}  // namespace mht::security
