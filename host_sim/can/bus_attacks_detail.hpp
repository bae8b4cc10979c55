// What the attack files share (bus_attacks.cpp: items 3, 5-7, 10; frame_auth_attacks.cpp:
// item 4): the failure outcome and the item-4 attacks' entry points.
#pragma once

#include <string>

#include "host_sim/can/bus_attacks.hpp"

namespace mht::hostcan::attack_detail {

inline constexpr int kReplyMs = 1500;  // how long a reply from the firmware may take

inline AttackOutcome failed(AttackOutcome o, const std::string& why) {
    o.detail = why;
    return o;
}

AttackOutcome forge_voltage(AttackContext& ctx);  // frame_auth_attacks.cpp
AttackOutcome forge_leader(AttackContext& ctx);   // frame_auth_attacks.cpp

}  // namespace mht::hostcan::attack_detail
