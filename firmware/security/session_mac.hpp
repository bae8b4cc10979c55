// The MAC that authenticates FirmwareAuthSession (epoch, last accepted counter) to a console:
//   SipHash-2-4(key, "S" | nonce u64 | epoch u32 | last_counter u32)    (little-endian)
// all 64 bits, sent as FirmwareAuthSessionTag. The nonce is the console's latest
// AuthChallenge: a session recorded earlier (another nonce) or forged (no key) does not verify,
// so a console never signs for an epoch the firmware has not reported to it now, nor jumps
// its counter to a value the firmware did not report. "S" keeps it apart from command MACs
// ("M"), so no session tag is ever a valid command tag or the reverse.
#pragma once

#include <cstdint>

#include "firmware/security/siphash.hpp"

namespace mht::security {

inline constexpr uint8_t kSessionMacDomain = 'S';

uint64_t session_mac(const SipHashKey& key, uint64_t nonce, uint32_t epoch, uint32_t last_counter);

}  // namespace mht::security
