// The authentication service (firmware/security/README.md): every received frame meets the
// command gate before the decoder. ModeRequest, OperatorHeartbeat, the setpoints, ParamWrite
// and ParamSave are held until their AuthTag verifies (this boot's epoch, the key, a counter
// above the last accepted) and are never decoded otherwise; each refusal is counted
// (FirmwareAuthErrors). ESTOP passes without a tag. Until a key and an epoch are set every
// authenticated command is refused (NoKey / NoEpoch). KeyProvision frames write the key
// (key_provisioning.hpp's rule) and key the gate at once.
#pragma once

#include <cstdint>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/can/can_frame.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/key_provisioning.hpp"
#include "firmware/storage/flash.hpp"

namespace mht {

class AuthService {
public:
    // What the receive path does with a frame after the gate.
    enum class Verdict : uint8_t {
        Consumed,  // held, refused, or a KeyProvision frame: nothing to decode
        Decode,    // decode `frame` as received (passed through, or ESTOP)
        Released,  // decode the released command in `released`
    };
    Verdict filter(const can::CanFrame& frame, can::CanFrame& released);

    // The key and this boot's epoch (0 = no epoch: nothing is authenticated this boot).
    void set_key(const security::SipHashKey& key, uint32_t epoch);
    // The epoch alone (no key in flash yet): a KeyProvision accepted later keys the gate.
    void set_epoch(uint32_t epoch) { epoch_ = epoch; }
    // Where KeyProvision frames write the key; without a store they are ignored.
    void attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                          security::ProvisioningCondition condition);

    can::AuthState state() const;
    const security::AuthCounts& counts() const { return gate_.counts(); }
    uint32_t epoch() const { return epoch_; }
    // FirmwareAuthSession: what a console needs to sign for this boot.
    void make_session(can::CanTransmitter& tx, can::CanFrame& frame) const;
    // FirmwareAuthErrors: the refusals by reason.
    void make_errors(can::CanTransmitter& tx, can::CanFrame& frame) const;

private:
    security::CommandAuthenticator gate_;
    security::KeyProvisioning provisioning_{storage::FlashDevice{}, 0, {}};
    bool key_store_attached_ = false;
    bool key_loaded_ = false;  // set_key() was called (with or without an epoch)
    uint32_t epoch_ = 0;
};

}  // namespace mht
