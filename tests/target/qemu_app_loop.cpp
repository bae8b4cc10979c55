// The firmware's real App (boot, then per tick: wait_for_tick, receive, step, send, watchdog,
// LED) on the QEMU HAL, ticking from SysTick. With no frame ever received (a silent bus) every
// tick must leave the step in IDLE with all twelve voltages zero and no fault, and the loop
// must run exactly as many ticks as the port provides. Run with -icount (WFI skips to the next
// SysTick).
#include "firmware/app/app.hpp"
#include "firmware/can/can_receiver.hpp"
#include "firmware/can/message_table.hpp"
#include "hal/hal.hpp"
#include "hal/qemu_m4/hal_qemu.hpp"
#include "hal/qemu_m4/semihosting.hpp"

namespace {

constexpr uint32_t kTicks = 300;
uint32_t provided = 0;
uint32_t voltage_frames = 0;
uint32_t status_frames = 0;
uint32_t bad_frames = 0;
mht::can::CanReceiver monitor(mht::can::kAllNodes);

bool next_tick() {
    if (provided == kTicks) return false;
    ++provided;
    return true;
}

bool silent(mht::can::CanFrame&, uint32_t&) { return false; }

// Every voltage frame all zero; every status IDLE without a fault.
void check_frame(const mht::can::CanFrame& f) {
    const mht::can::RxResult r = monitor.decode(f, 0);
    mht::can::JointVoltageCmdMsg v;
    mht::can::FirmwareStatusMsg s;
    if (r.read(v)) {
        ++voltage_frames;
        for (const mht::Q16 x : v.voltage)
            if (x != mht::Q16::zero()) ++bad_frames;
    } else if (r.read(s)) {
        ++status_frames;
        if (s.mode != mht::Mode::Idle || s.fault != 0) ++bad_frames;
    } else if (!r.accepted()) {
        ++bad_frames;
    }
}

}  // namespace

int main() {
    mht::qemu_m4::CanPort port;
    port.begin_tick = next_tick;
    port.receive = silent;
    port.send = check_frame;
    mht::qemu_m4::set_can_port(port);
    const uint32_t t0 = mht::qemu_m4::ticks_elapsed();
    mht::run_app();
    const uint32_t ticks = mht::qemu_m4::ticks_elapsed() - t0;
    using mht::qemu_m4::write_text;
    using mht::qemu_m4::write_u32;
    write_text("ticks provided ");
    write_u32(provided);
    write_text(", voltage frames ");
    write_u32(voltage_frames);
    write_text(", status frames ");
    write_u32(status_frames);
    write_text(", not IDLE/zero ");
    write_u32(bad_frames);
    write_text(", SysTick periods ");
    write_u32(ticks);
    write_text("\n");
    // The loop ends on the tick after the port ran dry: kTicks + 1 steps, four voltage frames
    // each, a status every 10th tick (100 ms).
    const uint32_t steps = kTicks + 1;
    const bool ok = provided == kTicks && voltage_frames == 4 * steps && status_frames == (steps + 9) / 10 &&
                    bad_frames == 0 && ticks >= kTicks;
    return ok ? 0 : 1;
}
