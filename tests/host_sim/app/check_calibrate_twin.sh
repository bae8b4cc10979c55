#!/usr/bin/env bash
# calibrate_twin_evaluate: tools/calibrate-twin --evaluate runs mht_sim on every target's
# scenario and calibration and writes a report naming each fitted parameter and each target;
# the physical targets are in their bands (the twin's fit holds, seed 1).
set -euo pipefail
tool=$1 sim=$2 out=$3
rm -rf "$out"
/usr/bin/python3 "$tool" --evaluate --seeds 1 --sim "$sim" --out "$out" >/dev/null
report="$out/report.md"
[ -s "$report" ] || { echo "no report at $report"; exit 1; }
for name in lf.kp_x lf.kp_y ground.mu_turn leg.stall_torque_nm; do
    grep -q "| $name |" "$report" || { echo "report lacks parameter $name"; exit 1; }
done
physical=$(grep -c '^| physical |.*| yes |$' "$report" || true)
echo "physical targets in band (seed 1): $physical of 6"
[ "$physical" -eq 6 ] || { grep '^| physical' "$report"; exit 1; }
