// hal.hpp for the FRDM-K64F: clocks, PIT, FlexCAN0, WDOG, the RGB LED and the FTFE flash
// (command key, boot epoch and the saved parameters). The App (firmware/app/app.hpp) does
// the rest, as on every board: until the sensors talk, every group is absent and the step
// stays in IDLE with zero voltages.
#include "hal/hal.hpp"

#include <cstdint>

#include "firmware/app/board.hpp"
#include "firmware/core/modes.hpp"
#include "firmware/core/time_units.hpp"
#include "hal/k64f/boot_reset.hpp"
#include "hal/k64f/clock.hpp"
#include "hal/k64f/flexcan.hpp"
#include "hal/k64f/ftfe_flash.hpp"
#include "hal/k64f/k64f_registers.hpp"
#include "hal/k64f/pit_timer.hpp"
#include "hal/k64f/provision_strap.hpp"
#include "hal/k64f/rgb_led.hpp"
#include "hal/k64f/watchdog.hpp"
#include "toolchain/fault_record.hpp"

namespace mht {
namespace {

constexpr uint32_t kControlRateHzInt = 1'000'000u / kControlPeriodUs;
static_assert(kControlRateHzInt * kControlPeriodUs == 1'000'000u, "integral control rate");

// Up to 23 frames in one tick (CanIo::kMaxTxFrames), 8 TX mailboxes: can_send waits for a
// free one (a frame takes ~135 us at 1 Mbit/s: 20 take ~2.7 ms), but never longer than this
// in one tick, so a dead bus cannot stall the loop.
constexpr uint32_t kTxBudgetUs = 3000;

struct BoardState {
    bool can_ready = false;
    uint32_t tick_overruns = 0;
    uint32_t tx_failures = 0;
    bool tx_started = false;  // a frame has been sent this tick; since tx_start_us
    uint32_t tx_start_us = 0;
    // cppcheck-suppress unusedStructMember ; read through flash() below, set at init
    storage::FlashDevice flash{};
    AppBootReport boot{};  // the boot outcome, for a debugger (also reported on CAN)
    bool strap = false;    // PROVISION strap, read once in init()
    BootReset reset{};
};
BoardState board;

}  // namespace

// The PROVISION strap (SW2 held at reset, provision_strap.hpp) allows one key over a present
// or corrupt one; the public development key is refused; the last reset's reason from the
// fault record and the RCM (boot_reset.hpp) - firmware/security/README.md "K64F". A sector
// erase at boot (up to ~115 ms) runs under the 100 ms watchdog: ftfe_flash.cpp feeds it.
BoardConfig board_config() {
    BoardConfig c;
    c.provisioning = security::ProvisioningCondition{board.strap, true};
    c.reset = board.reset;
    return c;
}
void board_booted(const AppBootReport& report) { board.boot = report; }

}  // namespace mht

namespace mht::hal {

void init() {
    // Before anything can fault again: the previous run's fault record and reset status.
    board.reset = k64f::boot_reset(k64f::rcm().SRS0, k64f::rcm().SRS1, runtime::take_fault_record());
    board.strap = k64f::provision_strap_set();
    if (!k64f::clock_init_120mhz()) {
        // Without the PLL every rate is wrong: stop here and let the watchdog reset us.
        for (;;) {
        }
    }
    k64f::led_init();
    k64f::led_show(Mode::Idle);
    k64f::pit_init(kControlRateHzInt);
    board.can_ready = k64f::can_init();
    board.flash = k64f::ftfe_flash_device();
}

uint32_t now_us() { return k64f::pit_now_us(); }

void wait_for_tick() {
    if (!k64f::pit_wait_period()) ++board.tick_overruns;
    board.tx_started = false;
}

bool running() { return true; }

bool can_receive(can::CanFrame& frame, uint32_t& rx_us) {
    if (!board.can_ready || !k64f::can_receive(frame)) return false;
    rx_us = k64f::pit_now_us();
    return true;
}

bool can_send(const can::CanFrame& frame) {
    if (!board.can_ready) return false;
    if (!board.tx_started) {
        board.tx_started = true;
        board.tx_start_us = k64f::pit_now_us();
    }
    while (!k64f::can_send(frame)) {
        if (k64f::pit_now_us() - board.tx_start_us > kTxBudgetUs) {
            ++board.tx_failures;
            return false;
        }
    }
    return true;
}

bool can_bus_off() { return board.can_ready && k64f::can_bus_off(); }

const storage::FlashDevice* flash() { return &board.flash; }

void watchdog_refresh() { k64f::watchdog_feed(); }

void indicate_mode(uint8_t mode) { k64f::led_show(static_cast<Mode>(mode)); }

}  // namespace mht::hal
