#include "toolchain/fault_record.hpp"

#include "toolchain/armv7m.hpp"
#include "toolchain/vector_table.hpp"

namespace mht::runtime {

namespace {

constexpr uint32_t kMagic = 0x46415554u;  // "FAUT"

struct NoInitRecord {
    uint32_t magic;
    uint32_t kind;
    uint32_t pc;
    uint32_t check;  // ~(magic ^ kind ^ pc)
};

// Not zeroed by init_memory(): the linker scripts place .noinit outside .bss.
__attribute__((section(".noinit"))) volatile NoInitRecord g_record;

uint32_t check_of(uint32_t kind, uint32_t pc) { return ~(kMagic ^ kind ^ pc); }

}  // namespace

void record_fault(FaultKind kind, uint32_t pc) {
    g_record.kind = static_cast<uint32_t>(kind);
    g_record.pc = pc;
    g_record.check = check_of(static_cast<uint32_t>(kind), pc);
    g_record.magic = kMagic;
}

FaultRecord take_fault_record() {
    FaultRecord r;
    const uint32_t kind = g_record.kind;
    const uint32_t pc = g_record.pc;
    const bool valid = g_record.magic == kMagic && g_record.check == check_of(kind, pc) &&
                       (kind == static_cast<uint32_t>(FaultKind::Nmi) ||
                        kind == static_cast<uint32_t>(FaultKind::HardFault));
    if (valid) {
        r.kind = static_cast<FaultKind>(kind);
        r.pc = pc;
    }
    g_record.magic = 0;
    g_record.check = 0;
    return r;
}

void system_reset() {
    constexpr uint32_t kVectKey = 0x05FAu << 16;
    constexpr uint32_t kSysResetReq = 1u << 2;
    asm volatile("dsb" ::: "memory");
    armv7m::scb().AIRCR = kVectKey | (armv7m::scb().AIRCR & (7u << 8)) | kSysResetReq;
    asm volatile("dsb" ::: "memory");
    for (;;) {
    }
}

bool g_reset_on_fault = false;

}  // namespace mht::runtime

// The exception frame is on the stack the faulting code used (EXC_RETURN bit 2); r1 = kind.
extern "C" __attribute__((naked)) void NMI_Handler() {
    asm volatile(
        "tst lr, #4\n"
        "ite eq\n"
        "mrseq r0, msp\n"
        "mrsne r0, psp\n"
        "movs r1, #1\n"
        "b mht_on_fault\n");
}

extern "C" __attribute__((naked)) void HardFault_Handler() {
    asm volatile(
        "tst lr, #4\n"
        "ite eq\n"
        "mrseq r0, msp\n"
        "mrsne r0, psp\n"
        "movs r1, #2\n"
        "b mht_on_fault\n");
}
