// The MAC of an authenticated operator command: SipHash-2-4 under the robot's key over
//   "M" | epoch u32 | CAN ID u16 | DLC u8 | data[DLC] | counter u32      (little-endian)
// truncated to its low 32 bits (the first four bytes of crypto_shorthash's output).
//
// What each input buys: the CAN ID and DLC bind the MAC to one message kind (a valid
// PostureSetpoint tag does not authenticate a ModeRequest with the same bytes); the counter is
// the freshness value (command_verifier.hpp); the epoch is the robot's boot number, so frames
// recorded before a reboot, when the receiver's counter memory starts over, do not verify.
// "M" separates this use of the key from any other (the key fingerprint uses "K").
//
// Truncation to 32 bits: one guess succeeds with probability 2^-32. At 1 Mbit/s a flood of
// 8-byte frames is ~8700 frames/s, so guessing one tag takes ~2^31/8700 s ~ 2.9 days of a
// saturated bus on average - a bus the robot cannot be driven over anyway, and every wrong
// guess is counted (CommandVerifier::counts().forged) for the operator to see.
#pragma once

#include <cstdint>

#include "firmware/security/siphash.hpp"

namespace mht::security {

inline constexpr uint8_t kCommandMacDomain = 'M';
inline constexpr uint32_t kMaxCommandBytes = 8;  // classic CAN payload

struct CommandMacInput {
    uint32_t epoch = 0;
    uint32_t can_id = 0;  // 11-bit
    uint8_t dlc = 0;      // 0..8
    const uint8_t* data = nullptr;
    uint32_t counter = 0;
};

// The full 64-bit SipHash-2-4 output; a DLC above 8 is clamped (the caller rejects such
// frames first). ParamWrite and ParamSave carry all of it (command_auth.hpp).
uint64_t command_mac64(const SipHashKey& key, const CommandMacInput& in);
// The truncated MAC: its low 32 bits.
inline uint32_t command_mac(const SipHashKey& key, const CommandMacInput& in) {
    return static_cast<uint32_t>(command_mac64(key, in));
}

// Constant-time equality of two tags (no early exit that would time-leak matching bytes).
constexpr bool tags_equal(uint32_t a, uint32_t b) { return (a ^ b) == 0u; }
constexpr bool tags_equal64(uint64_t a, uint64_t b) { return (a ^ b) == 0u; }

}  // namespace mht::security
