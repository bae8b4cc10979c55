// Issue 18 item 14 on the Cortex-M4 (QEMU mps2-an386): a forced HardFault is recorded by the
// handler in no-init RAM, the machine resets (AIRCR.SYSRESETREQ, as the K64F handler does),
// and the next boot takes the record - kind and faulting PC - and reports it in the
// FirmwareBootReport frame the App sends. Boot 1 faults on an undefined instruction (UDF,
// escalated to HardFault: UsageFault is not enabled); boot 2 checks and exits 0. Should the
// record not survive the reset, boot 2 faults again and the run times out (a failure).
#include <cstdint>

#include "firmware/app/boot_report.hpp"
#include "firmware/can/can_transmitter.hpp"
#include "hal/qemu_m4/semihosting.hpp"
#include "toolchain/fault_record.hpp"

namespace {

extern "C" __attribute__((noinline, naked)) void force_undefined_instruction() {
    asm volatile("udf #0\n");
}

int check(bool ok, const char* what) {
    mht::qemu_m4::write_text(ok ? "ok: " : "FAIL: ");
    mht::qemu_m4::write_text(what);
    mht::qemu_m4::write_text("\n");
    return ok ? 0 : 1;
}

}  // namespace

int main() {
    const mht::runtime::FaultRecord r = mht::runtime::take_fault_record();
    if (r.kind == mht::runtime::FaultKind::None) {
        mht::qemu_m4::write_text("boot 1: no fault record; forcing a HardFault\n");
        mht::runtime::g_reset_on_fault = true;
        force_undefined_instruction();
        return check(false, "the fault returned");
    }
    mht::qemu_m4::write_text("boot 2: fault record kind ");
    mht::qemu_m4::write_u32(static_cast<uint32_t>(r.kind));
    mht::qemu_m4::write_text(" pc ");
    mht::qemu_m4::write_hex32(r.pc);
    mht::qemu_m4::write_text("\n");
    const uint32_t udf = reinterpret_cast<uint32_t>(&force_undefined_instruction) & ~1u;
    int failures = check(r.kind == mht::runtime::FaultKind::HardFault, "recorded as a HardFault");
    failures += check(r.pc == udf, "the recorded PC is the UDF instruction");
    failures += check(mht::runtime::take_fault_record().kind == mht::runtime::FaultKind::None,
                      "the record is reported once");

    // What the App sends for it (firmware/app/boot_report.hpp, catalogue FirmwareBootReport).
    const mht::BootReset reset{mht::can::ResetReason::HardFault, r.pc};
    const mht::can::FirmwareBootReportMsg m = mht::make_boot_report(reset, mht::CommandAuthBoot{}, false);
    mht::can::CanTransmitter tx;
    mht::can::CanFrame f{};
    tx.encode(m, f);
    mht::qemu_m4::write_text("FirmwareBootReport frame:");
    for (uint32_t i = 0; i < f.dlc; ++i) {
        mht::qemu_m4::write_text(" ");
        mht::qemu_m4::write_hex32(f.data[i]);
    }
    mht::qemu_m4::write_text("\n");
    const uint32_t pc24 = uint32_t{f.data[5]} | (uint32_t{f.data[6]} << 8) | (uint32_t{f.data[7]} << 16);
    failures += check(f.id == mht::can::can_id::FirmwareBootReport && (f.data[0] & 0xF) == 6,
                      "the frame says HardFault (reset_reason 6)");
    failures += check(pc24 == (udf & 0xFFFFFFu), "the frame carries the faulting PC");
    return failures;
}
