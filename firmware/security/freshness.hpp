// Truncated freshness values (SecOC's "truncated freshness value"): a frame carries only the low
// `bits` bits of a 32-bit counter, the MAC covers all 32, and the receiver rebuilds the rest
// from what it already knows. Two rebuild rules, both pure functions (freshness_test.cpp):
//
//   freshness_after(last, wire, bits): the smallest value above `last` whose low bits are
//     `wire` (last + 1 .. last + 2^bits). For a sender whose counter the receiver follows
//     frame by frame (the firmware's actuation counter at a joint node): up to 2^bits - 1
//     lost frames in a row are bridged; a longer gap needs a FreshnessSync.
//   freshness_near(ref, wire, bits): the value in [ref - 2^(bits-1), ref + 2^(bits-1) - 1]
//     whose low bits are `wire`. For a counter the receiver knows independently (the
//     firmware's own counter, which a vision node's freshness tracks).
//
// All arithmetic is modulo 2^32 and "newer" is serial-number order (RFC 1982): a counter that
// ran 2^31 steps (248 days at 100 Hz) would need a new epoch, which every boot gives.
#pragma once

#include <cstdint>

namespace mht::security {

constexpr uint32_t freshness_mask(unsigned bits) { return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u; }

constexpr uint32_t freshness_after(uint32_t last, uint32_t wire, unsigned bits) {
    const uint32_t first = last + 1u;
    return first + ((wire - first) & freshness_mask(bits));
}

constexpr uint32_t freshness_near(uint32_t ref, uint32_t wire, unsigned bits) {
    const uint32_t lowest = ref - (1u << (bits - 1u));
    return lowest + ((wire - lowest) & freshness_mask(bits));
}

// a is strictly newer than b (serial-number order modulo 2^32).
constexpr bool freshness_newer(uint32_t a, uint32_t b) { return static_cast<int32_t>(a - b) > 0; }

}  // namespace mht::security
