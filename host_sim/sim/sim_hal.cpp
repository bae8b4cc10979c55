// The in-process board for mht_sim: the firmware's App runs unchanged and every HAL call
// lands in the installed SimSession. wait_for_tick() is where plant time advances by one
// control period; running() turns false at the end of the scenario. Every frame crosses an
// in-memory CAN bus to the plant's nodes (host_sim/can/in_process_bus.hpp), so this run and
// a lockstep HIL run are one computation.
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "firmware/app/board.hpp"
#include "hal/hal.hpp"
#include "host_sim/can/command_key.hpp"
#include "host_sim/can/in_process_bus.hpp"
#include "host_sim/sim/sim_session.hpp"

namespace mht {

namespace {
sim::SimSession& session() {
    sim::SimSession* s = sim::installed_session();
    if (s == nullptr) {
        std::fputs("mht_sim: internal error: HAL called with no simulation session\n", stderr);
        std::exit(1);
    }
    return *s;
}
std::optional<hostcan::InProcessBus> g_bus;
}  // namespace

// One boot, keyed before the first frame with the key the simulated operator signs with (it
// never leaves this process: the development key); every report every tick, as mht_fw_host
// in lockstep.
BoardConfig board_config() {
    BoardConfig c;
    c.ram_key = true;
    c.key = hostcan::kDevelopmentKey;
    c.epoch = hostcan::kInProcessEpoch;
    c.report_every_tick = true;
    return c;
}
void board_booted(const AppBootReport&) {}

}  // namespace mht

namespace mht::hal {

void init() { g_bus.emplace(session()); }
uint32_t now_us() { return session().now_us(); }
void wait_for_tick() {
    session().advance_tick();
    g_bus->begin_tick();
}
bool running() {
    if (g_bus) g_bus->end_tick();
    return session().running();
}
bool can_receive(can::CanFrame& frame, uint32_t& rx_us) { return g_bus->receive(frame, rx_us); }
bool can_send(const can::CanFrame& frame) { return g_bus->send(frame); }
bool can_bus_off() { return g_bus->bus_off(); }
const storage::FlashDevice* flash() { return nullptr; }
void watchdog_refresh() {}
void indicate_mode(uint8_t) {}

}  // namespace mht::hal
