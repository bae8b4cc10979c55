#!/usr/bin/env bash
# PIL bit-exactness of the App on the CAN path:
#   1. record a closed-loop in-process run on the host (simulator + the App over the in-memory
#      CAN bus): every frame the App received, with its stamp and each tick's clock, and every
#      frame it sent (tests/target/pil/can_log.hpp)
#   2. replay the received frames into the same App built for the Cortex-M4 on QEMU, through
#      the QEMU board's CAN port                             -> its frames must equal 1's sent
# Every byte of every frame is compared (cmp); a mismatch names the frame, its tick and ID.
# Usage: compare_can_replay.sh RECORDER QEMU_ELF SCENARIO.json WORKDIR MIN_TICKS
set -euo pipefail
[ $# -eq 5 ] || { echo "usage: $0 RECORDER QEMU_ELF SCENARIO.json WORKDIR MIN_TICKS" >&2; exit 2; }
recorder=$1 elf=$2 scenario=$3 work=$4 min_ticks=$5
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)

"$recorder" "$scenario" "$work/inputs.bin" "$work/outputs.bin" 1 "$work/rx.bin" "$work/host_tx.bin"
"$here/run_qemu.sh" --icount --timeout 900 "$elf" "$work/rx.bin" "$work/qemu_tx.bin" > "$work/qemu.out"
cat "$work/qemu.out"

header_bytes=16 frame_bytes=20
frames=$(( ($(stat -c %s "$work/host_tx.bin") - header_bytes) / frame_bytes ))
ticks=$(( ($(stat -c %s "$work/outputs.bin") - 16) / 160 ))
echo "recorded: $ticks ticks, $frames frames sent, $(( $(stat -c %s "$work/rx.bin") ))-byte rx log"
[ "$ticks" -ge "$min_ticks" ] || { echo "FAIL: only $ticks ticks recorded, need >= $min_ticks"; exit 1; }

word() {  # word FILE FRAME INDEX
    od -An -tu4 -j $((header_bytes + $2 * frame_bytes + $3 * 4)) -N 4 "$1" | tr -d ' '
}
compare() {  # compare LABEL FILE
    local label=$1 file=$2 first
    if [ "$(stat -c %s "$file")" -ne "$(stat -c %s "$work/host_tx.bin")" ]; then
        echo "FAIL: $label sent $(( ($(stat -c %s "$file") - header_bytes) / frame_bytes )) frames, the host $frames"
        return 1
    fi
    if first=$(cmp "$work/host_tx.bin" "$file" 2>&1); then
        echo "bit-exact: $label, $frames frames over $ticks ticks"
        return 0
    fi
    local byte=$(echo "$first" | sed -n 's/.*byte \([0-9]*\).*/\1/p')
    local n=$(( (byte - 1 - header_bytes) / frame_bytes ))
    printf 'MISMATCH: %s differs first at frame %d (tick %s, id 0x%03X)\n' "$label" "$n" \
        "$(word "$work/host_tx.bin" "$n" 0)" "$(word "$work/host_tx.bin" "$n" 1)"
    return 1
}

status=0
compare "Cortex-M4 (QEMU) App" "$work/qemu_tx.bin" || status=1

# The comparison must bite: one flipped data bit in one frame of a copy has to be found.
probe=$((frames / 2))
cp "$work/qemu_tx.bin" "$work/corrupted.bin"
offset=$((header_bytes + probe * frame_bytes + 12))
byte=$(od -An -tu1 -j "$offset" -N 1 "$work/corrupted.bin" | tr -d ' ')
printf "$(printf '\\x%02x' $((byte ^ 1)))" | dd of="$work/corrupted.bin" bs=1 seek="$offset" conv=notrunc status=none
if report=$(compare "corrupted copy" "$work/corrupted.bin"); then
    echo "FAIL: a corrupted frame log compared equal"; status=1
elif ! echo "$report" | grep -q "at frame $probe "; then
    echo "FAIL: corruption in frame $probe reported as: $report"; status=1
else
    echo "self-check: a one-bit corruption is found ($report)"
fi
exit $status
