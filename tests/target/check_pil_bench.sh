#!/usr/bin/env bash
# Keeps tools/pil-bench working: records the quarter_circle run, runs the benchmark program
# under -icount and requires every figure pil-bench.json needs, a positive value for each,
# and all recorded ticks replayed in each of the three number types. Figures are reported,
# not judged (goals are not pass/fail).
# Usage: check_pil_bench.sh RECORDER BENCH_ELF SCENARIO.json WORKDIR
set -euo pipefail
[ $# -eq 4 ] || { echo "usage: $0 RECORDER BENCH_ELF SCENARIO.json WORKDIR" >&2; exit 2; }
recorder=$1 elf=$2 scenario=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
"$recorder" "$scenario" "$work/inputs.bin" "$work/outputs.bin"
"$here/run_qemu.sh" --icount --timeout 600 "$elf" "$work/inputs.bin" > "$work/bench.log"
ticks=$(( ($(stat -c %s "$work/inputs.bin") - 16) / (64 * 4) ))
status=0
for key in fixed_step_instructions float_step_instructions double_step_instructions \
           sin_instructions atan2_instructions sqrt_instructions acos_instructions stack_bytes; do
    value=$(awk -v k="$key" '$1 == "BENCH" && $2 == k {print $3}' "$work/bench.log")
    if [ -z "$value" ] || ! awk -v v="$value" 'BEGIN {exit !(v > 0)}'; then
        echo "FAIL: $key missing or not positive ('$value')"; status=1
    else
        echo "ok   $key = $value"
    fi
done
for t in fixed float double; do
    n=$(awk -v k="${t}_step_ticks" '$1 == "BENCH" && $2 == k {print $3}' "$work/bench.log")
    if [ "${n:-0}" -ne "$ticks" ]; then
        echo "FAIL: ${t} replayed ${n:-0} of $ticks ticks"; status=1
    fi
done
[ "$status" -eq 0 ] || cat "$work/bench.log"
exit $status
