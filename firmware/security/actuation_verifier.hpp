// A joint node's check of the firmware's JointVoltageCmd frames (frame_mac.hpp): the MAC under
// the node key and this epoch over the frame and its freshness, rebuilt as the smallest value
// above the last accepted one with the frame's low 4 bits (freshness.hpp). So
//   - a forged frame with the next counter fails its MAC and changes nothing: the genuine frame
//     with that counter is still accepted (with E2E's alive counter the attacker's frame won
//     and the genuine one was refused as repeated);
//   - a replay (its counter at or below the last accepted) rebuilds to a newer counter and
//     fails; a replay of one of the last 16 is recognised and counted as such.
// FreshnessSync (the firmware's full epoch and counter, MAC 'F') sets where the counter is:
//   - a node without an epoch takes the one it names, its bits above the frame's 8 from the
//     plain FirmwareAuthSession (on_epoch_hint), its MAC checking the whole; a node with one
//     takes the nearest epoch at or above its own, so an older epoch's sync fails its MAC;
//   - within the epoch, the reference only moves forward: max(last, counter - 1) (the sync
//     precedes its tick's commands, so the command carrying `counter` is still taken). It
//     bridges gaps longer than 15 frames; a replayed sync changes nothing.
// A gap longer than the 4 bits bridge (more than 15 frames lost: a stalled node or firmware)
// is bridged at once when the node knows the time: verify(frame, now_us) then also tries the
// value nearest last + the ticks elapsed since the last accepted frame (one more MAC check, so
// 2^-23 per forged frame while starved); else the next FreshnessSync bridges it.
// The vision node tracks the firmware's counter through the same class (leader_auth.hpp).
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/security/frame_auth_counts.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::security {

class ActuationVerifier {
public:
    // The provisioned robot key: the node key is derived from it (the simulations hold the
    // robot key); set_node_key() for a node provisioned with the node key itself.
    void set_robot_key(const SipHashKey& robot_key);
    void set_node_key(const SipHashKey& node_key);
    // The firmware's epoch as FirmwareAuthSession states it (unauthenticated: only its high
    // bits are used, and only until a sync verified).
    void on_epoch_hint(uint32_t epoch) {
        hint_ = epoch;
        has_hint_ = true;
    }

    // A FreshnessSync frame (DLC 8).
    FrameVerdict on_sync(const can::CanFrame& frame);
    // A JointVoltageCmd frame (DLC 8); Accepted moves the reference to its freshness.
    FrameVerdict verify(const can::CanFrame& frame) { return verify(frame, 0, false); }
    // The same, received at the node's clock now_us (microseconds, wrapping).
    FrameVerdict verify(const can::CanFrame& frame, uint32_t now_us) { return verify(frame, now_us, true); }
    static constexpr uint32_t kTickUs = 10000;  // the firmware's counter rate (100 Hz)

    bool synced() const { return synced_; }
    uint32_t epoch() const { return epoch_; }
    uint32_t last() const { return last_; }            // freshness of the last accepted command
    uint32_t sync_counter() const { return sync_counter_; }  // counter of the last sync taken
    const FrameAuthCounts& counts() const { return counts_; }
    const FrameAuthCounts& sync_counts() const { return sync_counts_; }
    // The vision node signs its LeaderMeasurement frames with the same node key.
    const SipHashKey& node_key_for_signing() const { return node_key_; }

private:
    FrameVerdict verify(const can::CanFrame& frame, uint32_t now_us, bool timed);
    bool mac_ok(const can::CanFrame& frame, uint32_t freshness) const;

    SipHashKey node_key_{};
    bool accepted_at_known_ = false;
    uint32_t accepted_us_ = 0;
    bool has_key_ = false;
    bool synced_ = false;
    bool has_hint_ = false;
    uint32_t hint_ = 0;
    uint32_t epoch_ = 0;
    uint32_t last_ = 0;
    uint32_t sync_counter_ = 0;
    FrameAuthCounts counts_, sync_counts_;
};

}  // namespace mht::security
