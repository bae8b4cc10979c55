// The authentication service (firmware/security/README.md): every received frame meets the
// command gate before the decoder. ModeRequest, OperatorHeartbeat, the setpoints, ParamWrite
// and ParamSave are held until their AuthTag verifies (this boot's epoch, the key, a counter
// above the last accepted) and are never decoded otherwise; each refusal is counted
// (FirmwareAuthErrors). ESTOP passes without a tag. Until a key and an epoch are set every
// authenticated command is refused (NoKey / NoEpoch). KeyProvision frames write the key
// (key_provisioning.hpp's rule) and key the gate at once. An AuthChallenge's nonce makes the
// next tick (and every status period after) send FirmwareAuthSession with its
// FirmwareAuthSessionTag over that nonce (session_mac.hpp).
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
    Verdict filter(const can::CanFrame& frame, can::CanFrame& released, uint32_t now_us = 0);

    // The key and this boot's epoch (0 = no epoch: nothing is authenticated this boot).
    void set_key(const security::SipHashKey& key, uint32_t epoch);
    // The epoch alone (no key in flash yet): a KeyProvision accepted later keys the gate.
    void set_epoch(uint32_t epoch) { epoch_ = epoch; }
    // Where KeyProvision frames write the key (and the epoch log that binds the next epoch to
    // it); without a store they are ignored.
    void attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                          const uint32_t (&epoch_sectors)[2],
                          security::ProvisioningCondition condition);

    can::AuthState state() const;
    const security::AuthCounts& counts() const { return gate_.counts(); }
    uint32_t epoch() const { return epoch_; }
    // The node key (frame_mac.hpp: derived from the key) for the in-frame authentication of
    // JointVoltageCmd and LeaderMeasurement; valid when frame_keyed() (a key and an epoch).
    bool frame_keyed() const { return gate_.has_key(); }
    const security::SipHashKey& node_key() const { return node_key_; }
    // +1 each time the key or epoch changes (boot, provisioning): the frame authenticator
    // takes the new node key then.
    uint32_t key_generation() const { return key_generation_; }
    // FirmwareAuthSession: what a console needs to sign for this boot; then its
    // FirmwareAuthSessionTag over the latest challenge's nonce (all zero without a key).
    void make_session(can::CanTransmitter& tx, can::CanFrame& frame) const;
    void make_session_tag(can::CanTransmitter& tx, can::CanFrame& frame) const;
    // True once after an AuthChallenge: answer it at the next tick.
    bool take_session_due() {
        const bool due = session_due_;
        session_due_ = false;
        return due;
    }
    // FirmwareAuthErrors: the refusals by reason, the latched alarm and the lockout at now_us.
    void make_errors(can::CanTransmitter& tx, can::CanFrame& frame, uint32_t now_us) const;

private:
    security::CommandAuthenticator gate_;
    security::KeyProvisioning provisioning_{storage::FlashDevice{}, 0, {}};
    bool key_store_attached_ = false;
    bool key_loaded_ = false;  // set_key() was called (with or without an epoch)
    uint32_t epoch_ = 0;
    security::SipHashKey key_{};
    security::SipHashKey node_key_{};
    uint32_t key_generation_ = 0;
    uint64_t nonce_ = 0;
    bool session_due_ = false;
};

}  // namespace mht
