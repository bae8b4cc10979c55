// LeaderMeasurement's in-frame authentication (frame_mac.hpp, domain 'L'), both ends.
//
// Freshness: the firmware's actuation counter (+1 per control tick) as the vision node tracks
// it: one more than the newest counter it verified on the bus (FreshnessSync, and
// JointVoltageCmd_FL frames, which it checks as a joint node does: ActuationVerifier), and
// never less than its previous frame's + 1. So it runs neither ahead of a firmware that
// stalled nor behind one that ran on (a clock of its own would). The firmware rebuilds it from
// the frame's 4 bits as the value nearest its own counter ([own - 8, own + 7]:
// freshness_near) and accepts it only strictly above the last accepted one. So the vision node
// needs no counter memory of its own across its reboots, and a forged frame, a replay of an
// accepted one, or a frame recorded more than 8 ticks ago is refused (the last two fail the
// MAC or the order, counted forged or replayed).
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/security/actuation_verifier.hpp"
#include "firmware/security/frame_auth_counts.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::security {

// The firmware's side.
class LeaderVerifier {
public:
    // The node key and this boot's epoch; epoch 0 = no epoch (every frame NoKey).
    void set_key(const SipHashKey& node_key, uint32_t epoch);
    FrameVerdict verify(const can::CanFrame& frame, uint32_t own_counter);
    const FrameAuthCounts& counts() const { return counts_; }

private:
    SipHashKey node_key_{};
    uint32_t epoch_ = 0;
    bool has_key_ = false;
    bool accepted_any_ = false;
    uint32_t last_ = 0;
    FrameAuthCounts counts_;
};

// The vision node's side.
class LeaderSigner {
public:
    void set_robot_key(const SipHashKey& robot_key) { sync_.set_robot_key(robot_key); }
    void on_epoch_hint(uint32_t epoch) { sync_.on_epoch_hint(epoch); }
    // A FreshnessSync, or a JointVoltageCmd_FL (the firmware's counter of its latest tick);
    // other frames are ignored.
    void on_frame(const can::CanFrame& frame);
    bool ready() const { return sync_.synced(); }
    // Writes the freshness and MAC into a packed LeaderMeasurement frame; false (frame
    // unsigned) until a FreshnessSync verified.
    bool sign(can::CanFrame& frame);
    uint32_t last_freshness() const { return last_; }
    // The firmware's newest counter verified on the bus: a sender faster than the firmware's
    // tick holds a measurement while it has not moved (each frame would otherwise take the
    // freshness one further ahead, out of the firmware's window after 7).
    uint32_t firmware_counter() const { return sync_.last(); }

private:
    ActuationVerifier sync_;  // the joint nodes' rules: FreshnessSync, JointVoltageCmd_FL
    uint32_t epoch_ = 0;
    bool sent_any_ = false;
    uint32_t last_ = 0;
};

}  // namespace mht::security
