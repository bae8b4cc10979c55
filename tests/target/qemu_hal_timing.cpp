// The QEMU HAL's clock: ten wait_for_tick() calls span ten control periods of now_us(), and
// now_us() never goes backwards. Run with -icount shift=0, so virtual time is exact.
#include "firmware/core/time_units.hpp"
#include "hal/hal.hpp"
#include "hal/qemu_m4/hal_qemu.hpp"
#include "hal/qemu_m4/semihosting.hpp"

namespace {

int failures = 0;

void check(bool ok, const char* what, uint32_t value) {
    mht::qemu_m4::write_text(ok ? "ok   " : "FAIL ");
    mht::qemu_m4::write_text(what);
    mht::qemu_m4::write_text(" = ");
    mht::qemu_m4::write_u32(value);
    mht::qemu_m4::write_text("\n");
    if (!ok) ++failures;
}

}  // namespace

int main() {
    constexpr uint32_t kTicks = 10;
    mht::hal::init();
    mht::hal::wait_for_tick();  // align to a period boundary
    const uint32_t t0 = mht::hal::now_us();
    const uint32_t ticks0 = mht::qemu_m4::ticks_elapsed();
    uint32_t previous = t0;
    bool monotonic = true;
    for (uint32_t i = 0; i < kTicks; ++i) {
        mht::hal::wait_for_tick();
        const uint32_t now = mht::hal::now_us();
        monotonic = monotonic && now - previous < 2 * mht::kControlPeriodUs;
        previous = now;
    }
    const uint32_t elapsed = mht::hal::now_us() - t0;
    const uint32_t ticks = mht::qemu_m4::ticks_elapsed() - ticks0;
    check(ticks == kTicks, "ticks counted", ticks);
    const uint32_t expected = kTicks * mht::kControlPeriodUs;
    const uint32_t error = elapsed > expected ? elapsed - expected : expected - elapsed;
    check(error <= 5, "now_us over 10 periods (expected 100000 +- 5)", elapsed);
    check(monotonic, "now_us monotonic", monotonic ? 1u : 0u);
    return failures == 0 ? 0 : 1;
}
