// hal.hpp for QEMU mps2-an386: SysTick for time and the control period; CAN through the
// program's port (hal_qemu.hpp), e.g. files over semihosting.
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
CanPort port{};
bool source_exhausted = false;
BoardConfig config{};

}  // namespace

void set_can_port(const CanPort& p) {
    port = p;
    source_exhausted = false;
}
void set_board_config(const BoardConfig& c) { config = c; }

void systick_start_free_running() {
    armv7m::SysTick& st = armv7m::systick();
    st.CSR = 0;
    st.RVR = armv7m::kSysTickMask;
    st.CVR = 0;
    st.CSR = armv7m::kSysTickProcessorClock | armv7m::kSysTickEnable;
}

uint32_t ticks_elapsed() { return tick_count; }

}  // namespace mht::qemu_m4

namespace mht {
BoardConfig board_config() { return qemu_m4::config; }
void board_booted(const AppBootReport&) {}
}  // namespace mht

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
    if (qemu_m4::port.now_us != nullptr) return qemu_m4::port.now_us();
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
    if (qemu_m4::port.begin_tick != nullptr && !qemu_m4::source_exhausted && !qemu_m4::port.begin_tick())
        qemu_m4::source_exhausted = true;
}

bool running() { return !qemu_m4::source_exhausted; }

bool can_receive(can::CanFrame& frame, uint32_t& rx_us) {
    return qemu_m4::port.receive != nullptr && !qemu_m4::source_exhausted && qemu_m4::port.receive(frame, rx_us);
}

bool can_send(const can::CanFrame& frame) {
    if (qemu_m4::port.send == nullptr) return false;
    qemu_m4::port.send(frame);
    return true;
}

bool can_bus_off() { return qemu_m4::port.bus_off != nullptr && qemu_m4::port.bus_off(); }

const storage::FlashDevice* flash() { return nullptr; }

// QEMU models no watchdog.
void watchdog_refresh() {}

void indicate_mode(uint8_t mode) { (void)mode; }

}  // namespace mht::hal
