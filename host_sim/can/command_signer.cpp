#include "host_sim/can/command_signer.hpp"

#include <random>

#include "firmware/can/can_catalogue.hpp"
#include "firmware/security/command_auth.hpp"
#include "firmware/security/session_mac.hpp"

namespace mht::hostcan {

CommandSigner::CommandSigner(const security::SipHashKey& key) : key_(key) {}

can::CanFrame CommandSigner::challenge() {
    std::random_device rd;
    do {
        nonce_ = (uint64_t{rd()} << 32) | rd();
    } while (nonce_ == 0);  // 0 is the boot announcement's
    challenged_ = true;
    can::CanFrame f;
    f.id = can::can_id::AuthChallenge;
    f.dlc = 8;
    for (unsigned i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(nonce_ >> (8u * i));
    return f;
}

void CommandSigner::trust_session(uint32_t epoch, uint32_t last_counter) {
    if (epoch == 0) return;  // the firmware cannot authenticate this boot
    if (epoch != epoch_) {
        epoch_ = epoch;
        next_ = last_counter + 1;
    } else if (last_counter >= next_) {
        next_ = last_counter + 1;
    }
    verified_last_ = last_counter;
    epoch_mismatch_ = false;
}

void CommandSigner::on_session(uint32_t epoch, uint32_t last_counter) {
    seen_epoch_ = epoch;
    seen_last_ = last_counter;
    seen_ = true;
    if (!ready() || epoch == 0) return;
    if (epoch != epoch_) {
        epoch_mismatch_ = true;  // only a verified session may change the epoch
        return;
    }
    // Follow other consoles, bounded: never further than half the window past what the
    // firmware has proven, so a forged value cannot push the tags out of its window.
    if (last_counter >= next_ && last_counter - verified_last_ < security::kFreshnessWindow / 2)
        next_ = last_counter + 1;
}

void CommandSigner::on_session_tag(uint64_t mac) {
    if (!seen_) return;
    seen_ = false;
    const bool ours = challenged_ && security::tags_equal64(mac, security::session_mac(key_, nonce_, seen_epoch_, seen_last_));
    const bool boot = accept_boot_ && security::tags_equal64(mac, security::session_mac(key_, 0, seen_epoch_, seen_last_));
    if (ours || boot) trust_session(seen_epoch_, seen_last_);
    // Over our nonce (answered after our challenge) or the boot's, and still wrong: another key.
    if (!ours && !boot && challenged_) refused_ = true;
}

int CommandSigner::tags(const can::CanFrame& command, can::CanFrame (&out)[2]) {
    return security::make_auth_tags(key_, epoch_, command, next_++, out);
}

}  // namespace mht::hostcan
