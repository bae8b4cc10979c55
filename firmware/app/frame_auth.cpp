#include "firmware/app/frame_auth.hpp"

#include "firmware/security/frame_mac.hpp"

namespace mht {

namespace {
uint16_t clamp_10(uint32_t v) { return v > 1023u ? uint16_t{1023} : static_cast<uint16_t>(v); }
}  // namespace

void FrameAuth::follow_key() {
    if (generation_ == auth_.key_generation()) return;
    generation_ = auth_.key_generation();
    leader_.set_key(auth_.node_key(), auth_.frame_keyed() ? auth_.epoch() : 0u);
}

bool FrameAuth::admit(const can::CanFrame& frame) {
    // Another DLC goes on to the decoder, which refuses it (BadLength).
    if (frame.id != can::can_id::LeaderMeasurement || frame.dlc != 8) return true;
    follow_key();
    return leader_.verify(frame, counter_) == security::FrameVerdict::Accepted;
}

void FrameAuth::begin_tick() {
    follow_key();
    ++counter_;
}

bool FrameAuth::make_sync(can::CanTransmitter& tx, can::CanFrame& frame) {
    if ((counter_ - 1u) % kSyncPeriodTicks != 0u) return false;
    can::FreshnessSyncMsg m;
    m.epoch = static_cast<uint8_t>(auth_.epoch());
    m.counter = static_cast<int32_t>(counter_);
    if (signing()) m.mac = security::sync_mac(auth_.node_key(), auth_.epoch(), counter_);
    tx.encode(m, frame);
    return true;
}

void FrameAuth::sign_voltage(can::CanFrame& frame) const {
    if (signing()) {
        security::sign_frame(auth_.node_key(), security::kActuationMacDomain, auth_.epoch(), counter_, frame);
    } else {
        frame.data[3] = static_cast<uint8_t>((frame.data[3] & 0xF0u) | (counter_ & 0x0Fu));
    }
}

void FrameAuth::make_report(can::CanTransmitter& tx, can::CanFrame& frame) const {
    can::FirmwareFrameAuthMsg m;
    m.signing = signing();
    m.leader_forged = clamp_10(leader_.counts().forged + leader_.counts().no_key);
    m.leader_replayed = clamp_10(leader_.counts().replayed);
    m.leader_accepted = static_cast<uint16_t>(leader_.counts().accepted);
    tx.encode(m, frame);
}

}  // namespace mht
