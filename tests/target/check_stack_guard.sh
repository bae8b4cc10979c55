#!/usr/bin/env bash
# Checks that a stack overflow faults (issue 18 item 13): the stack region must start at the
# lowest address of the board's RAM (below which nothing is mapped), the initial SP must be
# its top (_estack), and no other allocated section may lie below the initial SP - so a stack
# growing down past _sstack hits unmapped memory (a bus fault) instead of data or unused RAM.
# Usage: check_stack_guard.sh ELF RAM_START
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 ELF RAM_START" >&2; exit 2; }
elf=$1 ram_start=$(($2))
objcopy=${OBJCOPY:-arm-none-eabi-objcopy}
nm=${NM:-arm-none-eabi-nm}
readelf=${READELF:-arm-none-eabi-readelf}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
hex() { printf 0x%08x "$1"; }

sym() { "$nm" "$elf" | awk -v s="$1" '$3 == s {print $1}'; }
sstack=$(sym _sstack); estack=$(sym _estack)
[ -n "$sstack" ] && [ -n "$estack" ] || fail "no _sstack/_estack symbols"
sstack=$((16#$sstack)); estack=$((16#$estack))
"$objcopy" -O binary --only-section=.isr_vector "$elf" "$work/vectors.bin"
read -r sp < <(od -An -tx4 -N 4 "$work/vectors.bin")
sp=$((16#$sp))
[ "$sp" -eq "$estack" ] || fail "initial SP $(hex $sp) is not _estack $(hex $estack)"
[ "$sstack" -eq "$ram_start" ] ||
    fail "stack bottom _sstack $(hex $sstack) is not the bottom of RAM $(hex $ram_start): an overflow runs into $((sstack - ram_start)) bytes of mapped RAM"
# Every allocated section other than .stack must start at or above the initial SP.
while read -r name addr size; do
    a=$((16#$addr)); n=$((16#$size))
    [ "$n" -eq 0 ] && continue
    if [ "$a" -ge "$ram_start" ] && [ "$a" -lt "$sp" ] && [ "$name" != ".stack" ]; then
        fail "section $name at $(hex $a) lies below the initial SP $(hex $sp), in the overflow's way"
    fi
done < <("$readelf" -SW "$elf" | sed -n 's/^ *\[ *[0-9]*\] //p' |
         awk '$1 ~ /^\./ && $0 ~ / WA| A/ {print $1, $3, $5}')
echo "OK: stack $(hex $sstack)..$(hex $estack) at the bottom of RAM $(hex $ram_start), initial SP $(hex $sp)"
