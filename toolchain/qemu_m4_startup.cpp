// QEMU mps2-an386 reset and vector table. main()'s return value becomes QEMU's exit status
// (semihosting SYS_EXIT_EXTENDED); any fault prints its name and exits with kFaultExitStatus,
// so a crash under PIL is a failed test, never a hang.
#include <cstdint>

#include "hal/qemu_m4/semihosting.hpp"
#include "toolchain/armv7m.hpp"
#include "toolchain/cortex_m4_runtime.hpp"
#include "toolchain/fault_record.hpp"
#include "toolchain/vector_table.hpp"

namespace {

constexpr int kFaultExitStatus = 125;

[[noreturn]] void fault(const char* name) {
    mht::qemu_m4::write_text("\n*** ");
    mht::qemu_m4::write_text(name);
    mht::qemu_m4::write_text(" CFSR=");
    mht::qemu_m4::write_hex32(mht::armv7m::scb().CFSR);
    mht::qemu_m4::write_text("\n");
    mht::qemu_m4::exit(kFaultExitStatus);
}

}  // namespace

extern "C" {

[[noreturn]] __attribute__((target("general-regs-only"))) void Reset_Handler() {
    mht::armv7m::enable_fpu();
    mht::runtime::init_memory();
    mht::runtime::run_static_constructors();
    mht::qemu_m4::exit(main());
}

// NMI and HardFault are recorded (toolchain/fault_record.hpp) before the program exits, or,
// when the program asked for it, the machine is reset so the next boot can report them.
[[noreturn]] void mht_on_fault(const uint32_t* frame, uint32_t kind) {
    mht::runtime::record_fault(static_cast<mht::runtime::FaultKind>(kind),
                               mht::runtime::stacked_pc(frame));
    if (mht::runtime::g_reset_on_fault) mht::runtime::system_reset();
    fault(kind == static_cast<uint32_t>(mht::runtime::FaultKind::Nmi) ? "NMI" : "HardFault");
}
void MemManage_Handler() { fault("MemManage"); }
void BusFault_Handler() { fault("BusFault"); }
void UsageFault_Handler() { fault("UsageFault"); }
void Default_Handler() { fault("unexpected interrupt"); }
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));

}  // extern "C"

// The AN386 image's NVIC has 32 interrupt lines.
__attribute__((section(".isr_vector"), used)) constexpr mht::runtime::VectorTable<32> kVectorTable =
    mht::runtime::make_vector_table<32>();
