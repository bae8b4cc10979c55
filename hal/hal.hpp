// The HAL contract: everything the firmware app loop needs from a board, and nothing more.
//
// One implementation per executable, chosen at link time (no virtual dispatch):
//   hal/k64f/      the FRDM-K64F board (FlexCAN0, PIT, WDOG, LED)
//   hal/qemu_m4/   QEMU mps2-an386 for processor-in-the-loop (semihosting, SysTick)
//   host_sim/      in-process virtual plant, and SocketCAN for hardware-in-the-loop
// A board HAL that talks CAN builds read_inputs/write_outputs from the firmware's codec, so
// every board feeds the control step the same StepInputs, ages included.
#pragma once

#include <cstdint>

#include "firmware/core/modes.hpp"
#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"

namespace mht::hal {

// Brings up clocks, timers and peripherals. Called once, before anything else.
void init();

// Monotonic microseconds; wraps modulo 2^32 (about 71 minutes), so compare by difference.
uint32_t now_us();

// Blocks until the next control period begins (kControlRateHz). On the host plant this is
// where simulated time advances by one period.
void wait_for_tick();

// False when a host harness ends the run; a board always returns true.
bool running();

// Fills this tick's inputs: the newest value of each sensor group with its age.
void read_inputs(StepInputs<Q16>& inputs);

// Sends this tick's voltages, status and telemetry.
void write_outputs(const StepOutputs<Q16>& outputs);

// Refreshes the hardware watchdog. Called from the control loop only, once per tick, so a
// stalled loop resets the board.
void watchdog_refresh();

// Shows the mode on the board's LED (no-op where there is none).
void indicate_mode(Mode mode);

}  // namespace mht::hal
