// mht_bus_attacker: tries the CAN attacks of issue 18 (items 3, 4, 5, 6, 7, 10) against a
// firmware running on a CAN interface (mht_fw_host in the vcan VM: tests/host_sim/can/
// hil_bus_attacks.sh), one line per attack and a table at the end.
//
//   mht_bus_attacker --can IFACE [--key FILE] [ATTACK ...]     (default: all, in order)
// The attacker has no key; --key (default: the development key) is the genuine console's,
// whose commands must still work under attack. Attacks: forge-session, inject-before-tag,
// read-flood, guess-tags, forge-voltage, forge-leader, estop-block (last: ESTOP latches). The firmware must be IDLE
// (parameter writes) and is left in ESTOP.
// Exit status: 0 every attack failed (the firmware held), 1 some attack got through,
// 2 bad input (no such interface or attack, bad key file).
#include <cstdio>
#include <iostream>
#include <memory>

#include "host_sim/can/bus_attacks.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/socketcan_bus.hpp"
#include "host_sim/cli/front_door.hpp"

int main(int argc, char** argv) {
    using namespace mht::hostcan;
    mht::cli::FrontDoor door("mht_bus_attacker", "mht_bus_attacker: CAN attacks against a running MHT firmware");
    CLI::App& app = door.app();
    std::string iface, key_file;
    std::vector<std::string> names;
    app.add_option("--can", iface, "CAN interface (vcan0 ...)")->required();
    app.add_option("--key", key_file, "the genuine console's key file (default: the development key)");
    app.add_option("attacks", names, "attacks to try (default: all)");
    return door.run(argc, argv, [&] {
        mht::security::SipHashKey key;
        try {
            key = key_or_development(key_file);
        } catch (const KeyFileError& e) {
            throw mht::cli::BadInput(std::string("--key ") + e.what());
        }
        std::unique_ptr<SocketCanBus> attacker, console;
        try {
            attacker = std::make_unique<SocketCanBus>(iface);
            console = std::make_unique<SocketCanBus>(iface);
        } catch (const CanError& e) {
            throw mht::cli::BadInput(std::string("--can: ") + e.what());
        }
        std::vector<std::pair<std::string, Attack>> chosen;
        for (const auto& a : bus_attacks()) {
            bool wanted = names.empty();
            for (const std::string& n : names) wanted = wanted || n == a.first;
            if (wanted) chosen.push_back(a);
        }
        for (const std::string& n : names) {
            bool known = false;
            for (const auto& a : bus_attacks()) known = known || n == a.first;
            if (!known) throw mht::cli::BadInput("no attack named " + n);
        }
        AttackContext ctx{*attacker, *console, key};
        std::vector<AttackOutcome> outcomes;
        for (const auto& [name, attack] : chosen) {
            outcomes.push_back(attack(ctx));
            const AttackOutcome& o = outcomes.back();
            std::printf("%-5s %s (item %s): %s\n", o.defended ? "held" : "FAIL", o.name.c_str(), o.item.c_str(),
                        o.detail.c_str());
            std::fflush(stdout);
        }
        int got_through = 0;
        std::printf("\n| item | attack | result |\n|---|---|---|\n");
        for (const AttackOutcome& o : outcomes) {
            std::printf("| %s | %s | %s |\n", o.item.c_str(), o.name.c_str(), o.defended ? "refused" : "GOT THROUGH");
            got_through += o.defended ? 0 : 1;
        }
        std::printf("%zu attacks, %d got through\n", outcomes.size(), got_through);
        return got_through == 0 ? 0 : 1;
    });
}
