// Why the last reset happened, when a fault handler knew: NMI_Handler and HardFault_Handler
// (k64f_startup.cpp; qemu_m4_startup.cpp records too) write the kind of fault and the
// faulting instruction's address into a record in no-init RAM (.noinit in the linker
// scripts: neither loaded nor zeroed at reset), then reset the chip at once instead of
// spinning until the watchdog fires. The next boot takes the record (and clears it) and
// reports it over CAN (FirmwareBootReport, firmware/app/boot_report.hpp).
// RAM holds garbage after power-up, so the record carries a magic word and a check word:
// garbage is read as "no record".
// A fault whose own exception entry cannot stack (a stack overflow past the bottom of RAM)
// locks the core up instead; the K64F resets on lockup and its reset controller says so.
#pragma once

#include <cstdint>

namespace mht::runtime {

enum class FaultKind : uint32_t { None = 0, Nmi = 1, HardFault = 2 };

struct FaultRecord {
    FaultKind kind = FaultKind::None;
    uint32_t pc = 0;  // stacked PC of the faulting context
};

void record_fault(FaultKind kind, uint32_t pc);
// The record left by the previous run, cleared so it is reported once; None when there is
// none (or RAM held garbage).
FaultRecord take_fault_record();

// The stacked PC of the exception frame `frame` (r0, r1, r2, r3, r12, lr, pc, xpsr).
inline uint32_t stacked_pc(const uint32_t* frame) { return frame[6]; }

// Requests a system reset (AIRCR.SYSRESETREQ) and waits for it.
[[noreturn]] void system_reset();

// QEMU programs exit on a fault (a crash is a failed test); a program that tests the record
// across a reset sets this so qemu_m4_startup.cpp resets instead. The K64F always resets.
extern bool g_reset_on_fault;

}  // namespace mht::runtime

// NMI_Handler and HardFault_Handler (fault_record.cpp) find the exception frame (MSP or PSP,
// from EXC_RETURN) and call this, defined by each board's startup code.
extern "C" [[noreturn]] void mht_on_fault(const uint32_t* frame, uint32_t kind);
