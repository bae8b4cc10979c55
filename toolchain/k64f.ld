/* FRDM-K64F: MK64FN1M0VLL12, 1 MiB program flash at 0, 256 KiB SRAM in two halves:
 *   SRAM_L 64 KiB  0x1FFF0000..0x1FFFFFFF (code bus)
 *   SRAM_U 192 KiB 0x20000000..0x2002FFFF (system bus)
 * No access may straddle 0x20000000, so every section lives in one half.
 * .data and .bss go to SRAM_U; the stack sits at the bottom of SRAM_L, growing down, so an
 * overflow runs off the bottom of SRAM (0x1FFF0000; nothing is mapped below it) and faults
 * instead of overwriting data or running silently through unused SRAM_L
 * (tests/target/check_stack_guard.sh). .noinit (the fault record, toolchain/fault_record.hpp)
 * sits right above the stack and is neither loaded nor zeroed, so it survives a reset.
 * 0x400..0x40F is the flash configuration field: only .flash_config may be placed there.
 * 0x410..0x41F stays erased: OpenOCD's kinetis driver writes the FCF on its own (fcf_source
 * protection) and, on parts with 256-bit flash, reports an error for a write that starts
 * right after it; the gap costs 16 bytes and removes the question.
 * 0xFB000..0xFFFFF (FLASH_STORAGE, five 4 KiB sectors at the top of program flash block 1) is
 * the firmware's persisted records (hal/k64f/ftfe_flash.hpp: key record, two boot-epoch
 * banks, two parameter banks). No section is placed there, and FLASH ends where it starts, so
 * an image that grows into it fails to link ("region FLASH overflowed") instead of being
 * erased by the next boot. It must stay in block 1 (>= 0x80000): the FTFE erases it while
 * the code runs from block 0. */

ENTRY(Reset_Handler)

MEMORY
{
    FLASH_VECTORS (rx) : ORIGIN = 0x00000000, LENGTH = 0x400
    FLASH_CONFIG  (r)  : ORIGIN = 0x00000400, LENGTH = 0x10
    FLASH         (rx) : ORIGIN = 0x00000420, LENGTH = 1024K - 0x420 - 20K
    FLASH_STORAGE (r)  : ORIGIN = 0x000FB000, LENGTH = 20K
    SRAM_L        (rw) : ORIGIN = 0x1FFF0000, LENGTH = 64K
    SRAM_U        (rw) : ORIGIN = 0x20000000, LENGTH = 192K
}

/* Twice the 2 KiB stack budget (ctest k64f_stack_budget bounds the control step, tools/pil-bench
 * paints the whole program); static RAM (.data + .bss + this) stays under 16 KiB. */
STACK_SIZE = 4K;

SECTIONS
{
    .isr_vector :
    {
        KEEP(*(.isr_vector))
    } > FLASH_VECTORS

    .flash_config :
    {
        KEEP(*(.flash_config))
    } > FLASH_CONFIG

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .init_array :
    {
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > FLASH

    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > SRAM_U AT > FLASH
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > SRAM_U

    .stack (ORIGIN(SRAM_L)) (NOLOAD) :
    {
        _sstack = .;
        . = . + STACK_SIZE;
        _estack = .;
    } > SRAM_L

    .noinit (NOLOAD) :
    {
        . = ALIGN(4);
        *(.noinit .noinit.*)
    } > SRAM_L

    /DISCARD/ :
    {
        *(.ARM.attributes.discard)
    }
}

ASSERT(SIZEOF(.flash_config) == 16, "the flash configuration field must be exactly 16 bytes")
ASSERT(ADDR(.flash_config) == 0x400, "the flash configuration field must be at 0x400")
ASSERT(ORIGIN(FLASH_STORAGE) == 0xFB000 && LENGTH(FLASH_STORAGE) == 5 * 4096,
       "FLASH_STORAGE must match kStorageBase/kStorageSectors in hal/k64f/ftfe_flash.hpp")
ASSERT(ORIGIN(FLASH_STORAGE) >= 0x80000, "FLASH_STORAGE must lie in program flash block 1")
ASSERT(ORIGIN(FLASH) + LENGTH(FLASH) == ORIGIN(FLASH_STORAGE), "FLASH ends where storage starts")
ASSERT(_sstack == ORIGIN(SRAM_L), "stack at the bottom of SRAM_L: an overflow must fault")
ASSERT(SIZEOF(.ARM.exidx) == 0, "unwind tables present: something was built with exceptions")
