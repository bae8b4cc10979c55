#!/usr/bin/env bash
# HIL on the MuJoCo plant: mht_fw_host + mht_plant --plant mujoco in lockstep over vcan0,
# inside the vcan VM (tools/vcan-vm), give the same timeseries.csv and metrics.json (all but
# wall_time_s) as mht_sim --plant mujoco in one process. Both build the plant through
# host_sim/mujoco/plant_selection.hpp, and MuJoCo is deterministic, so nothing may differ; the
# kinematic run of the same options must differ (the plant really is MuJoCo's).
# Short (quarter_circle, 5 s set-up + 2 s): MuJoCo runs ~0.3x real time under TCG.
#   MHT_BIN_DIR=build/host/bin MHT_SIM=build/host/bin/mht_sim tests/host_sim/can/hil_mujoco.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo"  # the guest runs COMMAND in this folder
bin=${MHT_BIN_DIR:-$repo/build/host/bin}
sim=${MHT_SIM:-$bin/mht_sim}
export MHT_BIN_DIR=$bin
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hil_mujoco.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
run_args="--scenario quarter_circle --seed 1 --duration 2"

# shellcheck disable=SC2086  # run_args is a list of words
"$sim" $run_args --plant mujoco --out "$scratch/sim" >/dev/null || { echo "FAIL mht_sim --plant mujoco"; exit 1; }
# shellcheck disable=SC2086
"$sim" $run_args --plant kinematic --out "$scratch/kin" >/dev/null || { echo "FAIL mht_sim"; exit 1; }
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

guest="
set -e
t0=\$(date +%s%N)
tools/hil --can vcan0 $run_args --plant mujoco --out /out/hil
t1=\$(date +%s%N)
echo \"guest_hil_seconds \$(( (t1 - t0) / 1000000 ))e-3\"
"
t0=$(date +%s%N)
vcan_vm --timeout 300 --out "$scratch/vm" -- bash -c "$guest" >"$scratch/vm.txt" 2>&1
status=$?
t1=$(date +%s%N)
cat "$scratch/vm.txt"
echo "VM boot + lockstep run: $(( (t1 - t0) / 1000000 )) ms, guest exit $status"
[ "$status" -eq 0 ] || { echo "FAIL the VM run"; echo "0 passed, 1 failed"; exit 1; }

python3 - "$scratch" <<'PY'
import json, sys
d = sys.argv[1]
passed = failed = 0
def check(name, ok, detail=""):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else "  " + detail))
    passed, failed = passed + ok, failed + (not ok)

sim = json.load(open(f"{d}/sim/metrics.json"))
hil = json.load(open(f"{d}/vm/hil/metrics.json"))
check("the HIL run was on the MuJoCo plant", hil.get("plant") == "mujoco", str(hil.get("plant")))
diff = {k: (sim.get(k), hil.get(k)) for k in set(sim) | set(hil) if k != "wall_time_s" and sim.get(k) != hil.get(k)}
check("HIL metrics.json equals the in-process MuJoCo run's (all but wall_time_s)", not diff, str(diff))
hil_ts = open(f"{d}/vm/hil/timeseries.csv").read()
check("HIL timeseries.csv equals the in-process MuJoCo run's", open(f"{d}/sim/timeseries.csv").read() == hil_ts)
check("... and differs from the kinematic plant's", open(f"{d}/kin/timeseries.csv").read() != hil_ts)
check("the run covered set-up and manoeuvre (7 s)", abs(hil["sim_time_s"] - 7.0) < 0.05, str(hil["sim_time_s"]))
print(f"lockstep HIL on MuJoCo inside the VM: {hil['sim_time_s']:.1f} s simulated in {hil['wall_time_s']:.2f} s = "
      f"{hil['sim_time_s'] / hil['wall_time_s']:.2f}x real time")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
