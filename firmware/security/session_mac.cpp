#include "firmware/security/session_mac.hpp"

namespace mht::security {

uint64_t session_mac(const SipHashKey& key, uint64_t nonce, uint32_t epoch, uint32_t last_counter) {
    uint8_t msg[1 + 8 + 4 + 4];
    msg[0] = kSessionMacDomain;
    for (unsigned i = 0; i < 8; ++i) msg[1 + i] = static_cast<uint8_t>(nonce >> (8u * i));
    for (unsigned i = 0; i < 4; ++i) msg[9 + i] = static_cast<uint8_t>(epoch >> (8u * i));
    for (unsigned i = 0; i < 4; ++i) msg[13 + i] = static_cast<uint8_t>(last_counter >> (8u * i));
    return siphash24(key, msg, sizeof msg);
}

}  // namespace mht::security
