// hal.hpp for the FRDM-K64F: clocks, PIT, FlexCAN0, WDOG, the RGB LED and the FTFE flash
// (command key, boot epoch and the saved parameters).
//
// Every input and output is a CAN frame through the firmware's CAN I/O layer
// (firmware/app/can_io.hpp), the same one the host HALs use: read_inputs drains the FlexCAN
// FIFO into it (each frame stamped with the PIT time at receipt) and takes the tick's
// StepInputs with their ages; write_outputs sends the voltage, status, rx-error, telemetry and
// parameter read-back frames it makes. Until the sensors talk, every group is absent and the
// step stays in IDLE with zero voltages.
#include "hal/hal.hpp"

#include <cstdint>

#include "firmware/app/app_loop.hpp"
#include "firmware/app/can_io.hpp"
#include "firmware/app/command_auth_boot.hpp"
#include "firmware/core/time_units.hpp"
#include "hal/k64f/clock.hpp"
#include "hal/k64f/flexcan.hpp"
#include "hal/k64f/ftfe_flash.hpp"
#include "hal/k64f/pit_timer.hpp"
#include "hal/k64f/rgb_led.hpp"
#include "hal/k64f/watchdog.hpp"

namespace mht::hal {
namespace {

constexpr uint32_t kControlRateHzInt = 1'000'000u / kControlPeriodUs;
static_assert(kControlRateHzInt * kControlPeriodUs == 1'000'000u, "integral control rate");

struct BoardState {
    bool can_ready = false;
    uint32_t tick_overruns = 0;
    uint32_t tx_failures = 0;
    uint32_t tick_start_us = 0;
    CommandAuthBoot auth{};  // the boot outcome, for a debugger (also reported on CAN)
    storage::ParamLoadOutcome params = storage::ParamLoadOutcome::Defaults;  // likewise
};
BoardState board;
// Static storage: the decoder state and the parameter scratch copy are a few hundred bytes.
CanIo g_can_io;

}  // namespace

void init() {
    if (!k64f::clock_init_120mhz()) {
        // Without the PLL every rate is wrong: stop here and let the watchdog reset us.
        for (;;) {
        }
    }
    k64f::led_init();
    k64f::led_show(Mode::Idle);
    k64f::pit_init(kControlRateHzInt);
    board.can_ready = k64f::can_init();
    g_can_io.use_posture_default(app_control_step().params().posture_default);
    // Command key and boot epoch from the FTFE window (hal/k64f/ftfe_flash.hpp), before the
    // first frame is received, so no command is checked against a stale epoch. The epoch erase
    // (up to ~115 ms) runs under the 100 ms watchdog: ftfe_flash.cpp feeds it while it waits.
    // No PROVISION strap GPIO yet: the physical override is off, so KeyProvision over CAN can
    // write a key only while none is valid (first provisioning); rotation needs SWD (erase the
    // key sector, then provision again) - firmware/security/README.md "K64F".
    const CommandAuthStore store{
        k64f::ftfe_flash_device(), k64f::kKeySector,
        {k64f::kEpochSectors[0], k64f::kEpochSectors[1]}};
    board.auth = boot_command_auth(g_can_io, store, security::ProvisioningCondition{false});
    // The saved parameter set (ParamSave) before the first control step; the outcome goes out
    // in the first tick's ParamSaveResult. Only reads: no flash stall at boot.
    const storage::ParamStoreLayout params{{k64f::kParamSectors[0], k64f::kParamSectors[1]}};
    board.params = g_can_io.boot_param_store(k64f::ftfe_flash_device(), params, app_control_step()).outcome;
}

uint32_t now_us() { return k64f::pit_now_us(); }

void wait_for_tick() {
    if (!k64f::pit_wait_period()) ++board.tick_overruns;
    board.tick_start_us = k64f::pit_now_us();
}

bool running() { return true; }

void read_inputs(StepInputs<Q16>& inputs) {
    if (board.can_ready) {
        g_can_io.set_bus_off(k64f::can_bus_off(), k64f::pit_now_us());
        k64f::CanFrame frame;
        while (k64f::can_receive(frame)) g_can_io.receive(frame, k64f::pit_now_us());
    }
    g_can_io.serve_params(app_control_step());
    g_can_io.fill_inputs(inputs, k64f::pit_now_us());
}

void write_outputs(const StepOutputs<Q16>& outputs) {
    if (!board.can_ready) return;
    k64f::CanFrame frames[CanIo::kMaxTxFrames];
    const uint32_t loop_us = k64f::pit_now_us() - board.tick_start_us;
    const int n = g_can_io.make_frames(outputs, loop_us, frames, CanIo::kMaxTxFrames);
    // Up to 13 frames in one tick, 8 TX mailboxes: wait for a free one (a frame takes ~135 us
    // at 1 Mbit/s), but never longer than kTxBudgetUs in all, so a dead bus cannot stall the loop.
    constexpr uint32_t kTxBudgetUs = 3000;
    const uint32_t start = k64f::pit_now_us();
    for (int i = 0; i < n; ++i) {
        while (!k64f::can_send(frames[i])) {
            if (k64f::pit_now_us() - start > kTxBudgetUs) {
                ++board.tx_failures;
                break;
            }
        }
    }
}

void watchdog_refresh() { k64f::watchdog_feed(); }

void indicate_mode(Mode mode) { k64f::led_show(mode); }

}  // namespace mht::hal
