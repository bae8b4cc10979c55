// What an in-frame verifier (actuation_verifier.hpp, leader_auth.hpp) decided about one frame,
// and its counts since boot.
#pragma once

#include <cstdint>

namespace mht::security {

enum class FrameVerdict : uint8_t {
    Accepted,
    NoKey,      // the receiver holds no node key (or, at the firmware, no epoch)
    NotSynced,  // a joint or vision node with no FreshnessSync yet: it cannot rebuild the freshness
    Forged,     // MAC wrong for the rebuilt freshness (wrong key, altered, forged, old replay)
    Replayed,   // MAC right for a freshness not above the last accepted one
};

struct FrameAuthCounts {
    uint32_t accepted = 0, no_key = 0, not_synced = 0, forged = 0, replayed = 0;

    FrameVerdict count(FrameVerdict v) {
        uint32_t& c = v == FrameVerdict::Accepted    ? accepted
                      : v == FrameVerdict::NoKey     ? no_key
                      : v == FrameVerdict::NotSynced ? not_synced
                      : v == FrameVerdict::Forged    ? forged
                                                     : replayed;
        if (c < UINT32_MAX) ++c;
        return v;
    }
};

}  // namespace mht::security
