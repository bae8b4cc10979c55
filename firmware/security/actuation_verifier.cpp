#include "firmware/security/actuation_verifier.hpp"

#include "firmware/security/frame_mac.hpp"
#include "firmware/security/freshness.hpp"

namespace mht::security {

namespace {
uint32_t get_u32(const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}
}  // namespace

void ActuationVerifier::set_robot_key(const SipHashKey& robot_key) { set_node_key(derive_node_key(robot_key)); }

void ActuationVerifier::set_node_key(const SipHashKey& node_key) {
    node_key_ = node_key;
    has_key_ = true;
    synced_ = false;  // another key: nothing known about its sender yet
}

FrameVerdict ActuationVerifier::on_sync(const can::CanFrame& f) {
    if (!has_key_) return sync_counts_.count(FrameVerdict::NoKey);
    if (f.dlc != 8) return sync_counts_.count(FrameVerdict::Forged);
    const uint32_t wire_epoch = f.data[3];
    const uint32_t counter = get_u32(&f.data[4]);
    uint32_t epoch = 0;
    if (synced_) {
        epoch = epoch_ + ((wire_epoch - epoch_) & freshness_mask(kSyncEpochBits));  // at or above
    } else if (has_hint_) {
        epoch = freshness_near(hint_, wire_epoch, kSyncEpochBits);
    } else {
        return sync_counts_.count(FrameVerdict::NotSynced);
    }
    if (!tags_equal24(sync_mac(node_key_, epoch, counter), frame_mac_field(f)))
        return sync_counts_.count(FrameVerdict::Forged);
    if (!synced_ || epoch != epoch_) {
        synced_ = true;
        epoch_ = epoch;
        last_ = counter - 1u;
    } else if (freshness_newer(last_, counter)) {
        return sync_counts_.count(FrameVerdict::Replayed);  // older than a command already taken
    } else if (freshness_newer(counter - 1u, last_)) {
        last_ = counter - 1u;
    }
    sync_counter_ = counter;
    return sync_counts_.count(FrameVerdict::Accepted);
}

bool ActuationVerifier::mac_ok(const can::CanFrame& f, uint32_t freshness) const {
    return tags_equal24(frame_mac(node_key_, kActuationMacDomain, epoch_, f, freshness), frame_mac_field(f));
}

FrameVerdict ActuationVerifier::verify(const can::CanFrame& f, uint32_t now_us, bool timed) {
    if (!has_key_) return counts_.count(FrameVerdict::NoKey);
    if (!synced_) return counts_.count(FrameVerdict::NotSynced);
    if (f.dlc != 8) return counts_.count(FrameVerdict::Forged);
    const uint32_t wire = frame_freshness_field(f);
    constexpr uint32_t kWindow = 1u << kFrameFreshnessBits;
    uint32_t fresh = freshness_after(last_, wire, kFrameFreshnessBits);
    bool ok = mac_ok(f, fresh);
    // Starved past the forward window: the value the elapsed time says, if it lies beyond it.
    const uint32_t elapsed = now_us - accepted_us_;
    if (!ok && timed && accepted_at_known_ && elapsed > (kWindow - 1u) * kTickUs) {
        const uint32_t by_clock = freshness_near(last_ + (elapsed + kTickUs / 2u) / kTickUs, wire, kFrameFreshnessBits);
        if (freshness_newer(by_clock, last_ + kWindow)) {
            fresh = by_clock;
            ok = mac_ok(f, fresh);
        }
    }
    if (ok) {
        last_ = fresh;
        if (timed) {
            accepted_at_known_ = true;
            accepted_us_ = now_us;
        }
        return counts_.count(FrameVerdict::Accepted);
    }
    // Not fresh: is it one of the last 16 accepted, sent again? (Only to name the rejection.)
    if (mac_ok(f, freshness_after(last_ - kWindow, wire, kFrameFreshnessBits)))
        return counts_.count(FrameVerdict::Replayed);
    return counts_.count(FrameVerdict::Forged);
}

}  // namespace mht::security
