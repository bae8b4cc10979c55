#include "firmware/app/auth_service.hpp"

#include "firmware/security/frame_mac.hpp"
#include "firmware/security/session_mac.hpp"

namespace mht {

namespace {
uint32_t saturating_add(uint32_t a, uint32_t b) { return a > UINT32_MAX - b ? UINT32_MAX : a + b; }
// FirmwareAuthSession's counters are 31-bit (the codec's int32 range).
uint32_t clamp_counter_field(uint32_t v) { return v > 0x7FFFFFFFu ? 0x7FFFFFFFu : v; }
uint16_t clamp_10(uint32_t v) { return v > 1023u ? uint16_t{1023} : static_cast<uint16_t>(v); }
}  // namespace

AuthService::Verdict AuthService::filter(const can::CanFrame& frame, can::CanFrame& released, uint32_t now_us) {
    if (frame.id == can::can_id::AuthChallenge) {
        if (frame.dlc == 8) {
            nonce_ = 0;
            for (unsigned i = 0; i < 8; ++i) nonce_ |= uint64_t{frame.data[i]} << (8u * i);
            session_due_ = true;  // one answer per tick however many challenges came
        }
        return Verdict::Consumed;
    }
    if (frame.id == security::kKeyProvisionId && key_store_attached_) {
        if (provisioning_.on_frame(frame) == security::ProvisioningStep::Done &&
            provisioning_.result() == security::ProvisionResult::Written) {
            set_key(provisioning_.key(), provisioning_.epoch());  // the epoch bound to it
        }
        return Verdict::Consumed;
    }
    // The gate first: a forged or replayed command never reaches the decoder, so it can
    // neither act nor disturb the E2E state of the genuine sender's ID.
    switch (gate_.on_frame(frame, released, now_us)) {
        case security::GateResult::Held:
        case security::GateResult::Rejected:
            return Verdict::Consumed;
        case security::GateResult::Released:
            return Verdict::Released;
        case security::GateResult::PassThrough:
        case security::GateResult::Estop:
            break;
    }
    return Verdict::Decode;
}

void AuthService::set_key(const security::SipHashKey& key, uint32_t epoch) {
    epoch_ = epoch;
    key_ = key;
    key_loaded_ = true;
    node_key_ = security::derive_node_key(key);
    ++key_generation_;
    if (epoch != 0) gate_.set_key(key, epoch);
}

void AuthService::attach_key_store(const storage::FlashDevice& flash, uint32_t key_sector,
                                   const uint32_t (&epoch_sectors)[2],
                                   security::ProvisioningCondition condition) {
    provisioning_ = security::KeyProvisioning(flash, key_sector, epoch_sectors, condition);
    key_store_attached_ = true;
}

can::AuthState AuthService::state() const {
    if (gate_.has_key()) return can::AuthState::Ready;
    return key_loaded_ ? can::AuthState::NoEpoch : can::AuthState::NoKey;
}

void AuthService::make_session(can::CanTransmitter& tx, can::CanFrame& frame) const {
    can::FirmwareAuthSessionMsg m;
    m.epoch = clamp_counter_field(epoch_);
    m.last_counter = clamp_counter_field(gate_.last_counter());
    tx.encode(m, frame);
}

void AuthService::make_session_tag(can::CanTransmitter& tx, can::CanFrame& frame) const {
    can::FirmwareAuthSessionTagMsg m;
    if (gate_.has_key()) {
        // The fields as sent (clamped), so the console verifies what it reads.
        const uint64_t mac = security::session_mac(key_, nonce_, clamp_counter_field(epoch_),
                                                   clamp_counter_field(gate_.last_counter()));
        m.mac[0] = static_cast<int32_t>(static_cast<uint32_t>(mac));
        m.mac[1] = static_cast<int32_t>(static_cast<uint32_t>(mac >> 32));
    }
    tx.encode(m, frame);
}

void AuthService::make_errors(can::CanTransmitter& tx, can::CanFrame& frame, uint32_t now_us) const {
    const security::AuthCounts& c = gate_.counts();
    can::FirmwareAuthErrorsMsg a;
    a.state = state();
    a.forged = clamp_10(c.forged);
    a.replayed = clamp_10(c.replayed);
    a.stale = clamp_10(c.stale);
    a.no_key = clamp_10(c.no_key);
    a.untagged = clamp_10(c.untagged);
    a.bad_tag = clamp_10(saturating_add(c.orphan_tag, c.malformed_tag));
    a.alarm = gate_.alarm();
    a.locked = gate_.locked(now_us);
    tx.encode(a, frame);
}

}  // namespace mht
