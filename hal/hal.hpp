// The HAL contract: the peripherals the firmware's App (firmware/app/app.hpp) needs from a
// board, and nothing more. Peripheral level: time, the tick, CAN, flash, watchdog, indicator.
// What the frames mean, the control step and the services are the App's, the same on every
// board.
//
// One implementation per executable, chosen at link time (no virtual dispatch):
//   hal/k64f/      the FRDM-K64F board (PIT, FlexCAN0, FTFE flash, WDOG, RGB LED)
//   hal/qemu_m4/   QEMU mps2-an386 for processor-in-the-loop (SysTick; CAN frames through
//                  semihosting, set up by the PIL program)
//   host_sim/      in-process virtual plant (sim/sim_hal.cpp), SocketCAN for HIL
//                  (can/socketcan_hal.cpp)
#pragma once

#include <cstdint>

#include "firmware/can/can_frame.hpp"
#include "firmware/storage/flash.hpp"

namespace mht::hal {

// Brings up clocks, timers and peripherals. Called once, by App::boot(), before anything else.
void init();

// Monotonic microseconds; wraps modulo 2^32 (about 71 minutes), so compare by difference.
uint32_t now_us();

// Blocks until the next control period begins (kControlRateHz). On the host plant this is
// where simulated time advances by one period (lockstep: where the plant's frames of the tick
// have arrived).
void wait_for_tick();

// False when a host harness ends the run; a board always returns true.
bool running();

// The next received frame and its receive time (now_us() at receipt); false when none is
// waiting. Never blocks.
bool can_receive(can::CanFrame& frame, uint32_t& rx_us);

// Queues a frame for sending; false when it could not be (no free mailbox within the board's
// budget for the tick, or the bus is off). Never blocks longer than that budget.
bool can_send(const can::CanFrame& frame);

// The CAN controller is bus-off (K64F FlexCAN ESR1, SocketCAN CAN_ERR_BUSOFF, the simulator's
// injected bus-off). Recovery is the controller's own.
bool can_bus_off();

// The board's storage window (storage::FlashDevice sectors: key 0, boot-epoch banks 1-2,
// parameter banks 3-4), or nullptr on a board without one.
const storage::FlashDevice* flash();

// Refreshes the hardware watchdog. Called once per tick, so a stalled loop resets the board.
void watchdog_refresh();

// Shows the mode (firmware/core/modes.hpp Mode, as its number) where the board can.
void indicate_mode(uint8_t mode);

}  // namespace mht::hal
