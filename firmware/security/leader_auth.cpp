#include "firmware/security/leader_auth.hpp"

#include "firmware/can/can_catalogue.hpp"
#include "firmware/security/frame_mac.hpp"
#include "firmware/security/freshness.hpp"

namespace mht::security {

void LeaderVerifier::set_key(const SipHashKey& node_key, uint32_t epoch) {
    node_key_ = node_key;
    epoch_ = epoch;
    has_key_ = epoch != 0;
    accepted_any_ = false;
}

FrameVerdict LeaderVerifier::verify(const can::CanFrame& f, uint32_t own_counter) {
    if (!has_key_) return counts_.count(FrameVerdict::NoKey);
    if (f.dlc != 8) return counts_.count(FrameVerdict::Forged);
    const uint32_t freshness = freshness_near(own_counter, frame_freshness_field(f), kFrameFreshnessBits);
    if (!tags_equal24(frame_mac(node_key_, kLeaderMacDomain, epoch_, f, freshness), frame_mac_field(f)))
        return counts_.count(FrameVerdict::Forged);
    if (accepted_any_ && !freshness_newer(freshness, last_)) return counts_.count(FrameVerdict::Replayed);
    accepted_any_ = true;
    last_ = freshness;
    return counts_.count(FrameVerdict::Accepted);
}

void LeaderSigner::on_frame(const can::CanFrame& frame) {
    if (frame.id == can::can_id::JointVoltageCmd_FL) {
        sync_.verify(frame);  // moves sync_.last() to the firmware's newest counter
        return;
    }
    if (frame.id != can::can_id::FreshnessSync || sync_.on_sync(frame) != FrameVerdict::Accepted) return;
    if (sync_.epoch() != epoch_) sent_any_ = false;  // a new boot of the firmware: start over
    epoch_ = sync_.epoch();
}

bool LeaderSigner::sign(can::CanFrame& frame) {
    if (!ready()) return false;
    uint32_t freshness = sync_.last() + 1u;
    if (sent_any_ && !freshness_newer(freshness, last_)) freshness = last_ + 1u;
    sign_frame(sync_.node_key_for_signing(), kLeaderMacDomain, epoch_, freshness, frame);
    sent_any_ = true;
    last_ = freshness;
    return true;
}

}  // namespace mht::security
