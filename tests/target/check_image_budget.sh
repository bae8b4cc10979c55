#!/usr/bin/env bash
# The K64F image's memory budget (issue 17): flash = everything loaded from flash (vectors,
# flash configuration, code, constants, unwind index, init array, and .data's initial values)
# and static RAM = .data + .bss + the stack the linker script reserves. Fails naming the
# figure that is over.
# Usage: check_image_budget.sh ELF FLASH_MAX_BYTES RAM_MAX_BYTES
set -euo pipefail
[ $# -eq 3 ] || { echo "usage: $0 ELF FLASH_MAX_BYTES RAM_MAX_BYTES" >&2; exit 2; }
elf=$1 flash_max=$2 ram_max=$3
[ -f "$elf" ] || { echo "check_image_budget.sh: no file $elf" >&2; exit 2; }
sizes=$(arm-none-eabi-size -A "$elf")
section() { echo "$sizes" | awk -v s="$1" '$1 == s {print $2; found=1} END {if (!found) print 0}'; }
flash=0
for s in .isr_vector .flash_config .text .ARM.exidx .init_array .data; do
    flash=$((flash + $(section "$s")))
done
ram=$(( $(section .data) + $(section .bss) + $(section .stack) ))
echo "flash $flash of $flash_max bytes; static RAM $ram of $ram_max bytes (data $(section .data), bss $(section .bss), stack $(section .stack))"
status=0
[ "$flash" -le "$flash_max" ] || { echo "FAIL: flash $flash > $flash_max"; status=1; }
[ "$ram" -le "$ram_max" ] || { echo "FAIL: static RAM $ram > $ram_max"; status=1; }
[ "$(section .stack)" -gt 0 ] || { echo "FAIL: no .stack section (the budget would not count it)"; status=1; }
exit $status
