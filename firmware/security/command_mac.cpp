#include "firmware/security/command_mac.hpp"

namespace mht::security {

namespace {
void put_u32(uint8_t* p, uint32_t v) {
    for (unsigned i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8u * i));
}
}  // namespace

uint64_t command_mac64(const SipHashKey& key, const CommandMacInput& in) {
    // 1 + 4 + 2 + 1 + 8 + 4 = 20 bytes at most: on the stack, no allocation.
    uint8_t msg[1 + 4 + 2 + 1 + kMaxCommandBytes + 4];
    const uint32_t dlc = in.dlc > kMaxCommandBytes ? kMaxCommandBytes : uint32_t{in.dlc};
    msg[0] = kCommandMacDomain;
    put_u32(&msg[1], in.epoch);
    msg[5] = static_cast<uint8_t>(in.can_id);
    msg[6] = static_cast<uint8_t>(in.can_id >> 8);
    msg[7] = static_cast<uint8_t>(dlc);
    constexpr uint32_t kDataOffset = 8;
    for (uint32_t i = 0; i < dlc; ++i) msg[kDataOffset + i] = in.data[i];
    put_u32(&msg[kDataOffset + dlc], in.counter);
    return siphash24(key, msg, kDataOffset + dlc + 4);
}

}  // namespace mht::security
