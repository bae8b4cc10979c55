// The bus attacker's attacks (mht_bus_attacker, issue 18 items 3, 4, 5, 6, 7 and 10), each
// against a running firmware on a CAN interface. An attack has two sides on two sockets: the
// attacker (no key: sniffs and injects) and, where the attack is on the operator's commands,
// a genuine console (OperatorConsole with the robot's key) whose commands must still work
// (item 4: the console's socket is also where a genuine joint node and vision node listen).
// Each attack judges itself from what the firmware answers on the bus and says whether the
// firmware held (defended) or the attack got through.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "firmware/can/can_transmitter.hpp"
#include "firmware/security/siphash.hpp"
#include "host_sim/can/can_bus.hpp"

namespace mht::hostcan {

struct AttackOutcome {
    std::string name;     // e.g. "estop-block"
    std::string item;     // the issue item it tries
    bool defended = false;
    std::string detail;   // what was seen, with numbers
};

struct AttackContext {
    CanBus& attacker;  // the attacker's socket
    CanBus& console;   // the genuine console's socket
    security::SipHashKey key;  // the console's (the attacker never uses it)
    // The console's encoder for the commands an attack signs itself, one for the whole run: the
    // firmware checks each ID's E2E alive counter after the tag, so one sender's counters
    // must run on from attack to attack.
    can::CanTransmitter genuine_tx{};
};

using Attack = std::function<AttackOutcome(AttackContext&)>;

// The attacks by name, in the order `all` runs them (ESTOP last: it latches).
const std::vector<std::pair<std::string, Attack>>& bus_attacks();

}  // namespace mht::hostcan
