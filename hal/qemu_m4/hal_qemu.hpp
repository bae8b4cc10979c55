// Extras of the QEMU board beyond hal.hpp: where inputs come from and outputs go.
//
// QEMU has no CAN bus. A program running the control loop on QEMU plugs in an input source
// (e.g. a recording read over semihosting) and an output sink; without them read_inputs
// reports every group absent and write_outputs drops the outputs, as on a silent bus.
// running() turns false once the source is exhausted, which ends the loop.
#pragma once

#include <cstdint>

#include "firmware/core/step_io.hpp"
#include "firmware/math/q16.hpp"
#include "toolchain/armv7m.hpp"

namespace mht::qemu_m4 {

// Returns false when it has no more ticks.
using InputSource = bool (*)(StepInputs<Q16>& inputs);
using OutputSink = void (*)(const StepOutputs<Q16>& outputs);

void set_input_source(InputSource source);
void set_output_sink(OutputSink sink);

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
