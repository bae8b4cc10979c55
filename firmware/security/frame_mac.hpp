// In-frame authentication of the actuation and sensor frames (JointVoltageCmd, LeaderMeasurement,
// FreshnessSync; firmware/security/README.md), as AUTOSAR SecOC profiles do it: the frame itself
// carries a truncated MAC (24 bits, in bits 0..23 where E2E had its CRC) and a truncated
// freshness value (freshness.hpp).
//
// Key: the joint and vision nodes hold the *node key*, derived from the provisioned robot key
//   node key = SipHash-2-4(key, "MHT node key" | 0) | SipHash-2-4(key, "MHT node key" | 1)
// (16 bytes, little-endian halves). A node never holds the operator-command key, so a joint
// driver's firmware that leaks cannot sign operator commands, and the node-key MACs are in
// another domain than the operator MACs ("M", "S") twice over: another key and their own
// domain bytes.
//
// MAC = low 24 bits of SipHash-2-4(node key, domain u8 | epoch u32 | CAN ID u16 | freshness u32 |
//       frame bytes 3..7), all little-endian; domain 'A' JointVoltageCmd, 'L' LeaderMeasurement.
// FreshnessSync: low 24 bits of SipHash-2-4(node key, 'F' | epoch u32 | counter u32).
// The epoch is the firmware's boot epoch (boot_epoch.hpp), so frames recorded before a reboot
// never verify after it, whatever the counter.
//
// 24 bits: one blind guess succeeds with p = 2^-24 (6e-8). A forged JointVoltageCmd that did
// get through drives one leg for one 10 ms tick before the genuine next frame replaces it; at a
// saturated bus (~8700 frames/s) the expected time to one such tick is ~32 min, and every
// failure is counted. SecOC's common CAN profile uses the same 24-bit truncation.
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/security/siphash.hpp"

namespace mht::security {

inline constexpr uint8_t kActuationMacDomain = 'A';
inline constexpr uint8_t kLeaderMacDomain = 'L';
inline constexpr uint8_t kFreshnessSyncMacDomain = 'F';
inline constexpr uint32_t kFrameMacMask = 0xFFFFFFu;  // 24 bits
inline constexpr int kFrameMacBytes = 3;             // data bytes 0..2
inline constexpr unsigned kFrameFreshnessBits = 4;   // bits 24..27
inline constexpr unsigned kSyncEpochBits = 8;        // FreshnessSync bits 24..31

SipHashKey derive_node_key(const SipHashKey& robot_key);

// The MAC of a JointVoltageCmd or LeaderMeasurement frame (DLC 8) under `domain`.
uint32_t frame_mac(const SipHashKey& node_key, uint8_t domain, uint32_t epoch, const can::CanFrame& frame,
                   uint32_t freshness);
uint32_t sync_mac(const SipHashKey& node_key, uint32_t epoch, uint32_t counter);

// The wire fields: MAC in bits 0..23, freshness (or FreshnessSync's epoch byte) in bits 24..27.
constexpr uint32_t frame_mac_field(const can::CanFrame& f) {
    return uint32_t{f.data[0]} | (uint32_t{f.data[1]} << 8) | (uint32_t{f.data[2]} << 16);
}
constexpr uint32_t frame_freshness_field(const can::CanFrame& f) { return f.data[3] & 0x0Fu; }
// Writes the freshness nibble, then the MAC over the frame as it will go out.
void sign_frame(const SipHashKey& node_key, uint8_t domain, uint32_t epoch, uint32_t freshness, can::CanFrame& f);

// Constant-time comparison of two 24-bit tags.
constexpr bool tags_equal24(uint32_t a, uint32_t b) { return ((a ^ b) & kFrameMacMask) == 0u; }

}  // namespace mht::security
