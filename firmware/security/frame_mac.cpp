#include "firmware/security/frame_mac.hpp"

namespace mht::security {

namespace {
void put_u32(uint8_t* p, uint32_t v) {
    for (unsigned i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8u * i));
}
constexpr uint8_t kNodeKeyLabel[] = {'M', 'H', 'T', ' ', 'n', 'o', 'd', 'e', ' ', 'k', 'e', 'y'};
constexpr uint32_t kLabelBytes = sizeof kNodeKeyLabel;
}  // namespace

SipHashKey derive_node_key(const SipHashKey& robot_key) {
    uint8_t msg[kLabelBytes + 1];
    for (uint32_t i = 0; i < kLabelBytes; ++i) msg[i] = kNodeKeyLabel[i];
    SipHashKey out{};
    for (uint8_t half = 0; half < 2; ++half) {
        msg[kLabelBytes] = half;
        const uint64_t h = siphash24(robot_key, msg, kLabelBytes + 1);
        for (unsigned i = 0; i < 8; ++i) out.bytes[8u * half + i] = static_cast<uint8_t>(h >> (8u * i));
    }
    return out;
}

uint32_t frame_mac(const SipHashKey& node_key, uint8_t domain, uint32_t epoch, const can::CanFrame& frame,
                   uint32_t freshness) {
    // 1 + 4 + 2 + 4 + 5 = 16 bytes: the frame less its MAC bytes.
    uint8_t msg[16];
    msg[0] = domain;
    put_u32(&msg[1], epoch);
    msg[5] = static_cast<uint8_t>(frame.id);
    msg[6] = static_cast<uint8_t>(frame.id >> 8);
    put_u32(&msg[7], freshness);
    for (int i = kFrameMacBytes; i < 8; ++i) msg[11 + i - kFrameMacBytes] = frame.data[i];
    return static_cast<uint32_t>(siphash24(node_key, msg, sizeof msg)) & kFrameMacMask;
}

uint32_t sync_mac(const SipHashKey& node_key, uint32_t epoch, uint32_t counter) {
    uint8_t msg[9];
    msg[0] = kFreshnessSyncMacDomain;
    put_u32(&msg[1], epoch);
    put_u32(&msg[5], counter);
    return static_cast<uint32_t>(siphash24(node_key, msg, sizeof msg)) & kFrameMacMask;
}

void sign_frame(const SipHashKey& node_key, uint8_t domain, uint32_t epoch, uint32_t freshness, can::CanFrame& f) {
    f.data[3] = static_cast<uint8_t>((f.data[3] & 0xF0u) | (freshness & 0x0Fu));
    const uint32_t mac = frame_mac(node_key, domain, epoch, f, freshness);
    for (int i = 0; i < kFrameMacBytes; ++i) f.data[i] = static_cast<uint8_t>(mac >> (8 * i));
}

}  // namespace mht::security
