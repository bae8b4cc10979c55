// FRDM-K64F (MK64FN1M0VLL12) reset and vector table, and the flash configuration field.
//
// Reset order: watchdog first (configured, not disabled: see hal/k64f/watchdog.hpp), then
// the FPU (the hard-float build may use it anywhere after this), then .data/.bss, static
// constructors and main(). main() never returns on the board; if it did, the loop below
// stops refreshing the watchdog and the chip resets.
#include <cstdint>

#include "hal/k64f/k64f_registers.hpp"
#include "hal/k64f/watchdog.hpp"
#include "toolchain/armv7m.hpp"
#include "toolchain/cortex_m4_runtime.hpp"
#include "toolchain/fault_record.hpp"
#include "toolchain/vector_table.hpp"

namespace {

// Every other unexpected exception or interrupt stops here; the watchdog then resets the chip.
[[noreturn]] void halt() {
    for (;;) {
    }
}

}  // namespace

extern "C" {

// No FP register may be touched before CPACR grants access.
[[noreturn]] __attribute__((target("general-regs-only"))) void Reset_Handler() {
    mht::k64f::watchdog_start_at_reset();
    mht::armv7m::enable_fpu();
    mht::runtime::init_memory();
    mht::runtime::run_static_constructors();
    main();
    halt();
}

void Default_Handler() { halt(); }
// NMI (SW3 on the FRDM-K64F drives the NMI pin) and HardFault (every fault: the configurable
// ones are not enabled, so they escalate): recorded for the next boot, then an immediate reset
// (toolchain/fault_record.hpp), not a silent wait for the watchdog.
[[noreturn]] void mht_on_fault(const uint32_t* frame, uint32_t kind) {
    mht::runtime::record_fault(static_cast<mht::runtime::FaultKind>(kind),
                               mht::runtime::stacked_pc(frame));
    mht::runtime::system_reset();
}
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));

}  // extern "C"

// 16 core exceptions + the K64's 86 interrupts (IRQ 0 DMA0 .. IRQ 85 ENET error). The HAL
// polls every peripheral, so each interrupt goes to the default handler.
__attribute__((section(".isr_vector"), used)) constexpr mht::runtime::VectorTable<86> kVectorTable =
    mht::runtime::make_vector_table<86>();

// The flash configuration field, placed at 0x400 by toolchain/k64f.ld and checked byte for
// byte by tests/target/check_flash_config.sh. All 0xFF except FSEC: no backdoor key, no
// flash region protected, default boot options, and the chip UNSECURED (FSEC = 0xFE).
__attribute__((section(".flash_config"), used)) const mht::k64f::FlashConfigField
    kFlashConfigField = {
        {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF},  // backdoor key (disabled)
        {0xFF, 0xFF, 0xFF, 0xFF},                          // FPROT3..0: nothing protected
        mht::k64f::kFsecUnsecured,                         // FSEC
        0xFF,                                              // FOPT
        0xFF,                                              // FEPROT
        0xFF,                                              // FDPROT
};
