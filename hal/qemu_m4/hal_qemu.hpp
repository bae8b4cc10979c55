// Extras of the QEMU board beyond hal.hpp: where its CAN frames come from and go, and its clock.
//
// QEMU's mps2-an386 has no CAN controller. A program running the App on QEMU plugs in a CAN
// port (e.g. frames read from and written to host files over semihosting); without one the
// bus is silent and frames sent are dropped. running() turns false once the port's
// begin_tick() says there are no more ticks (the tick it said so still runs, as on a silent
// bus), which ends the loop.
#pragma once

#include <cstdint>

#include "firmware/app/board.hpp"
#include "firmware/can/can_frame.hpp"
#include "toolchain/armv7m.hpp"

namespace mht::qemu_m4 {

struct CanPort {
    bool (*begin_tick)() = nullptr;                                 // false: no more ticks
    bool (*receive)(can::CanFrame& frame, uint32_t& rx_us) = nullptr;  // this tick's next frame
    void (*send)(const can::CanFrame& frame) = nullptr;
    bool (*bus_off)() = nullptr;  // nullptr: never bus-off
    // A replay's clock (the recorded now_us() of each tick), so ages are bit-exact with the
    // host run; nullptr: SysTick time.
    uint32_t (*now_us)() = nullptr;
};

void set_can_port(const CanPort& port);
// What App::boot() asks the board for (default: no key, no announcement).
void set_board_config(const BoardConfig& config);

// SysTick runs from the 25 MHz processor clock of the mps2 model. Under `-icount shift=0`
// QEMU's virtual clock advances 1 ns per instruction, so one SysTick count is exactly 40
// instructions: the basis of the PIL instruction counts.
constexpr uint32_t kSysTickHz = 25'000'000;
constexpr uint32_t kInstructionsPerSysTickCount = 1'000'000'000u / kSysTickHz;

// Free-running SysTick (reload 2^24 - 1, no interrupt) for measurements; 24-bit down-counter.
void systick_start_free_running();
inline uint32_t systick_count() { return armv7m::systick().CVR; }

uint32_t ticks_elapsed();  // control ticks since init (SysTick interrupts)

}  // namespace mht::qemu_m4
