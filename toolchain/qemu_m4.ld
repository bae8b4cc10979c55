/* QEMU mps2-an386 (ARM MPS2 with the AN386 FPGA image: Cortex-M4 with FPU). Memory map from
 * QEMU's hw/arm/mps2.c, confirmed with `info mtree` on Debian's qemu-system-arm 7.2:
 *   0x00000000..0x003FFFFF  ZBT SSRAM1, 4 MiB (code; the vector table is read from 0)
 *   0x20000000..0x203FFFFF  ZBT SSRAM2/3, 4 MiB (data)
 *   0x21000000..0x21FFFFFF  PSRAM, 16 MiB (unused)
 * Both are RAM in QEMU, but the image is laid out like the K64F's (code + .data load image
 * in the low region, copied at reset), so the PIL run exercises the same start-up path. */

ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rw) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 64K;

SECTIONS
{
    .isr_vector :
    {
        KEEP(*(.isr_vector))
    } > CODE

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > CODE

    .init_array :
    {
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
    } > CODE

    .data :
    {
        . = ALIGN(4);
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > CODE
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        _sbss = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM

    /* The fault record (toolchain/fault_record.hpp): neither loaded nor zeroed. */
    .noinit (NOLOAD) :
    {
        . = ALIGN(4);
        *(.noinit .noinit.*)
    } > RAM

    .stack (ORIGIN(RAM) + LENGTH(RAM) - STACK_SIZE) (NOLOAD) :
    {
        _sstack = .;
        . = . + STACK_SIZE;
        _estack = .;
    } > RAM
}
