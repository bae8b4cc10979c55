// The sender's half of authenticated commands (firmware/security/command_auth.hpp), for every
// host program that commands the firmware: the simulated operator (PlantNode) and mht_ctl.
//
// It signs with the robot's key for the firmware's current boot epoch. It learns epoch and
// counter only from a FirmwareAuthSession whose FirmwareAuthSessionTag verifies over this
// signer's latest AuthChallenge nonce (challenge(); session_mac.hpp), so a forged session can
// neither make it sign for an epoch the firmware has not reached (recorded, then replayed after
// the reboot) nor jump its counter. A verified session of a new epoch restarts the counter at
// last + 1. Between verifications it follows other consoles' commands from unverified
// sessions of the same epoch, forward only and at most kFreshnessWindow / 2 past the last
// verified counter, so even a forged one leaves its tags inside the firmware's window.
// Without a verified session it cannot sign (ready() false).
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::hostcan {

class CommandSigner {
public:
    explicit CommandSigner(const security::SipHashKey& key);

    // accept: also trust sessions tagged over nonce 0 (the firmware's boot announcement, before
    // any challenge). For the lockstep plant, whose firmware answers no challenge before the
    // first tick; a replayed announcement can only make it sign for an old epoch (refused).
    void accept_boot_announcement(bool accept) { accept_boot_ = accept; }

    // A new AuthChallenge frame (a fresh random nonce; earlier nonces no longer verify).
    can::CanFrame challenge();
    // FirmwareAuthSession, then the FirmwareAuthSessionTag that follows it.
    void on_session(uint32_t epoch, uint32_t last_counter);
    void on_session_tag(uint64_t mac);
    // A session known to be genuine (the in-process run, no bus in between).
    void trust_session(uint32_t epoch, uint32_t last_counter);
    // True when an unverified session named another epoch (the firmware rebooted?): challenge.
    bool wants_challenge() const { return !ready() || epoch_mismatch_; }

    bool ready() const { return epoch_ != 0; }
    // A session came but its tag did not verify with this key (the robot holds another key,
    // or none): nothing this signer signs would be accepted.
    bool session_refused() const { return !ready() && refused_; }
    uint32_t epoch() const { return epoch_; }
    uint32_t next_counter() const { return next_; }

    // The AuthTag (and for ParamWrite/ParamSave the AuthTagExt) frames that follow `command`
    // on the bus; uses up one counter value. Returns how many (1 or 2).
    int tags(const can::CanFrame& command, can::CanFrame (&out)[2]);

private:
    security::SipHashKey key_;
    uint64_t nonce_ = 0;
    bool challenged_ = false;
    bool accept_boot_ = false;
    uint32_t seen_epoch_ = 0, seen_last_ = 0;  // the latest session frame, not yet verified
    bool seen_ = false;
    bool refused_ = false;
    bool epoch_mismatch_ = false;
    uint32_t epoch_ = 0;
    uint32_t verified_last_ = 0;
    uint32_t next_ = 1;
};

}  // namespace mht::hostcan
