// hal.hpp for QEMU mps2-an386: SysTick for time and the control period, semihosting for I/O.
#include "hal/hal.hpp"

#include "firmware/core/time_units.hpp"
#include "hal/qemu_m4/hal_qemu.hpp"
#include "hal/qemu_m4/semihosting.hpp"
#include "toolchain/armv7m.hpp"

namespace mht::qemu_m4 {
namespace {

constexpr uint32_t kCountsPerTick = kSysTickHz / 1'000'000u * kControlPeriodUs;
static_assert(kCountsPerTick - 1u <= armv7m::kSysTickMask, "SysTick reload fits 24 bits");
constexpr uint32_t kCountsPerUs = kSysTickHz / 1'000'000u;

volatile uint32_t tick_count = 0;
InputSource input_source = nullptr;
OutputSink output_sink = nullptr;
bool source_exhausted = false;

}  // namespace

void set_input_source(InputSource source) {
    input_source = source;
    source_exhausted = false;
}
void set_output_sink(OutputSink sink) { output_sink = sink; }

void systick_start_free_running() {
    armv7m::SysTick& st = armv7m::systick();
    st.CSR = 0;
    st.RVR = armv7m::kSysTickMask;
    st.CVR = 0;
    st.CSR = armv7m::kSysTickProcessorClock | armv7m::kSysTickEnable;
}

uint32_t ticks_elapsed() { return tick_count; }

}  // namespace mht::qemu_m4

extern "C" void SysTick_Handler() {
    mht::qemu_m4::tick_count = mht::qemu_m4::tick_count + 1u;
}

namespace mht::hal {

void init() {
    armv7m::SysTick& st = armv7m::systick();
    st.CSR = 0;
    st.RVR = qemu_m4::kCountsPerTick - 1u;
    st.CVR = 0;
    st.CSR = armv7m::kSysTickProcessorClock | armv7m::kSysTickInterrupt | armv7m::kSysTickEnable;
}

uint32_t now_us() {
    // Tick count and counter read consistently: retry if a tick interrupt came in between.
    uint32_t ticks = 0, counter = 0;
    do {
        ticks = qemu_m4::tick_count;
        counter = armv7m::systick().CVR;
    } while (ticks != qemu_m4::tick_count);
    // The counter runs N-1 ... 1, 0 and interrupts on reaching 0, so 0 is the first count of
    // the new period and N-1 the second: counts into the period = (N - counter) mod N.
    const uint32_t n = qemu_m4::kCountsPerTick;
    const uint32_t into_tick = ((n - counter) % n) / qemu_m4::kCountsPerUs;
    return ticks * kControlPeriodUs + into_tick;
}

// WFI lets QEMU skip idle time (with -icount the virtual clock jumps to the next timer).
void wait_for_tick() {
    const uint32_t start = qemu_m4::tick_count;
    while (qemu_m4::tick_count == start) armv7m::wfi();
}

bool running() { return !qemu_m4::source_exhausted; }

void read_inputs(StepInputs<Q16>& inputs) {
    if (qemu_m4::input_source != nullptr && !qemu_m4::source_exhausted) {
        if (qemu_m4::input_source(inputs)) return;
        qemu_m4::source_exhausted = true;
    }
    inputs = StepInputs<Q16>{};
    inputs.command_age_us = UINT32_MAX;
}

void write_outputs(const StepOutputs<Q16>& outputs) {
    if (qemu_m4::output_sink != nullptr) qemu_m4::output_sink(outputs);
}

// QEMU models no watchdog.
void watchdog_refresh() {}

void indicate_mode(Mode mode) { (void)mode; }

}  // namespace mht::hal
