#!/usr/bin/env bash
# PIL bit-exactness of the whole control step:
#   1. record a closed-loop in-process run (simulator + run_app on the host): every tick's
#      StepInputs and the StepOutputs the host build answered
#   2. replay the inputs through the host build, open loop      -> must equal 1's outputs
#   3. replay the inputs through the Cortex-M4 build on QEMU    -> must equal 1's outputs
# Every output word of every tick is compared (cmp); a mismatch names the tick and the word.
# Usage: compare_step_replay.sh RECORDER HOST_REPLAY QEMU_ELF SCENARIO.json WORKDIR MIN_TICKS [OPTION...]
# (OPTIONs go to the recorder: --controller enhanced, --fault SPEC, --duration S)
set -euo pipefail
[ $# -ge 6 ] || { echo "usage: $0 RECORDER HOST_REPLAY QEMU_ELF SCENARIO.json WORKDIR MIN_TICKS [OPTION...]" >&2; exit 2; }
recorder=$1 host=$2 elf=$3 scenario=$4 work=$5 min_ticks=$6
shift 6
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
inputs=$work/inputs.bin
closed=$work/closed_loop_outputs.bin

"$recorder" "$scenario" "$inputs" "$closed" "$@"
"$host" "$inputs" "$work/host_outputs.bin" > "$work/host.out"
"$here/run_qemu.sh" --timeout 600 "$elf" "$inputs" "$work/qemu_outputs.bin" > "$work/qemu.out"

header_bytes=16
record_bytes=$((40 * 4))
ticks=$(( ($(stat -c %s "$closed") - header_bytes) / record_bytes ))
echo "recorded ticks: $ticks (input file $(stat -c %s "$inputs") bytes)"
[ "$ticks" -ge "$min_ticks" ] || { echo "FAIL: only $ticks ticks recorded, need >= $min_ticks"; exit 1; }

# Word names of one output record (tests/target/pil/step_words.hpp, visit_outputs).
names=()
for j in $(seq 0 11); do names+=("voltage[$j]"); done
names+=(mode fault limit_flags e_x e_y v_cmd omega_cmd v_est omega_est)
for j in $(seq 0 11); do names+=("joint_rate_cmd[$j]"); done
names+=(pitch roll height wheel_x[0] wheel_x[1] wheel_x[2] wheel_x[3])

compare() {  # compare LABEL FILE
    local label=$1 file=$2 first
    if [ "$(stat -c %s "$file")" -ne "$(stat -c %s "$closed")" ]; then
        echo "FAIL: $label wrote $(stat -c %s "$file") bytes, the recording has $(stat -c %s "$closed")"
        return 1
    fi
    if first=$(cmp "$closed" "$file" 2>&1); then
        echo "bit-exact: $label, $ticks ticks x 40 words"
        return 0
    fi
    # cmp: "... differ: byte N, line M" (N counts from 1)
    local byte=$(echo "$first" | sed -n 's/.*byte \([0-9]*\).*/\1/p')
    local offset=$((byte - 1 - header_bytes))
    local tick=$((offset / record_bytes)) word=$(((offset % record_bytes) / 4))
    echo "MISMATCH: $label differs from the closed-loop run first at tick $tick, word $word (${names[$word]:-?})"
    return 1
}

status=0
compare "host replay" "$work/host_outputs.bin" || status=1
compare "Cortex-M4 (QEMU) replay" "$work/qemu_outputs.bin" || status=1

# The comparison must bite: one flipped bit in one word of a copy has to be found, at the
# right tick and word.
probe_tick=$((ticks / 2)) probe_word=5
cp "$work/qemu_outputs.bin" "$work/corrupted.bin"
offset=$((header_bytes + probe_tick * record_bytes + probe_word * 4))
byte=$(od -An -tu1 -j "$offset" -N 1 "$work/corrupted.bin" | tr -d ' ')
printf "$(printf '\\x%02x' $((byte ^ 1)))" |
    dd of="$work/corrupted.bin" bs=1 seek="$offset" conv=notrunc status=none
if report=$(compare "corrupted copy" "$work/corrupted.bin"); then
    echo "FAIL: a corrupted output file compared equal"; status=1
elif ! echo "$report" | grep -q "tick $probe_tick, word $probe_word "; then
    echo "FAIL: corruption at tick $probe_tick word $probe_word reported as: $report"; status=1
else
    echo "self-check: a one-bit corruption is found ($report)"
fi
grep -h '^PIL ' "$work/host.out" "$work/qemu.out" | sed 's/^/  /'
exit $status
