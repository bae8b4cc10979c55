#!/usr/bin/env bash
# HIL in lockstep over vcan0, inside the vcan VM (tools/vcan-vm):
#  1. quarter_circle, seed 1: mht_fw_host + mht_plant over vcan0 give the same metrics.json
#     (every key but wall_time_s) and the same timeseries.csv as the in-process mht_sim run.
#     They are one computation: mht_sim moves the same frames through the same codec over an
#     in-memory bus (host_sim/can/in_process_bus.hpp), so nothing may differ.
#  2. heartbeat loss: the operator's setpoints stop at t = 1 s; the firmware reports the
#     command-watchdog fault within the watchdog time (0.5 s) + 1 control period of the last
#     setpoint frame in the candump log, the wheels stop, the posture is held.
# Prints the VM's boot+test time and the lockstep real-time factor inside the VM.
#   MHT_BIN_DIR=build/host/bin MHT_SIM=build/host/bin/mht_sim tests/host_sim/can/hil_lockstep.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo"  # the guest runs COMMAND in this folder
bin=${MHT_BIN_DIR:-$repo/build/host/bin}
sim=${MHT_SIM:-$bin/mht_sim}
export MHT_BIN_DIR=$bin
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hil_lockstep.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

"$sim" --scenario quarter_circle --seed 1 --out "$scratch/sim" >/dev/null || { echo "FAIL mht_sim"; exit 1; }
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

guest='
set -e
t0=$(date +%s%N)
tools/hil --can vcan0 --scenario quarter_circle --seed 1 --out /out/hil
t1=$(date +%s%N)
echo "guest_hil_seconds $(( (t1 - t0) / 1000000 ))e-3"
tools/hil --can vcan0 --scenario quarter_circle --seed 1 --duration 3 --operator-silent-after 1.0 --out /out/hb
'
t0=$(date +%s%N)
vcan_vm --timeout 500 --out "$scratch/vm" -- bash -c "$guest" >"$scratch/vm.txt" 2>&1
status=$?
t1=$(date +%s%N)
cat "$scratch/vm.txt"
echo "VM boot + lockstep runs: $(( (t1 - t0) / 1000000 )) ms, guest exit $status"
[ "$status" -eq 0 ] || { echo "FAIL the VM run"; echo "0 passed, 1 failed"; exit 1; }

python3 - "$scratch" <<'PY'
import csv, json, sys
d = sys.argv[1]
passed = failed = 0
def check(name, ok, detail=""):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else "  " + detail))
    passed, failed = passed + ok, failed + (not ok)

sim = json.load(open(f"{d}/sim/metrics.json"))
hil = json.load(open(f"{d}/vm/hil/metrics.json"))
diff = {k: (sim.get(k), hil.get(k)) for k in set(sim) | set(hil) if k != "wall_time_s" and sim.get(k) != hil.get(k)}
check("HIL metrics.json equals the in-process run's (all but wall_time_s)", not diff, str(diff))
check("HIL timeseries.csv equals the in-process run's",
      open(f"{d}/sim/timeseries.csv").read() == open(f"{d}/vm/hil/timeseries.csv").read())
print(f"lockstep HIL inside the VM: {hil['sim_time_s']:.1f} s simulated in {hil['wall_time_s']:.2f} s = "
      f"{hil['sim_time_s'] / hil['wall_time_s']:.1f}x real time")
lines = open(f"{d}/vm/hil/can.log").read().splitlines()
check("the plant logged every frame in candump -L format",
      len(lines) > 5000 * 10 and all(l.startswith("(") and " vcan0 " in l and "#" in l for l in lines))

# Heartbeat loss. Log times are session time (the manoeuvre starts 5 s in).
setup = hb_setup = json.load(open(f"{d}/vm/hb/metrics.json"))["setup_duration_s"]
hb = json.load(open(f"{d}/vm/hb/metrics.json"))
last_cmd = max(float(l[1:l.index(")")]) for l in open(f"{d}/vm/hb/can.log") if " vcan0 310#" in l or " vcan0 311#" in l) - setup
faults = [f for f in hb["faults"] if (int(f["code"], 0) if isinstance(f["code"], str) else f["code"]) & 0xFF00 == 0x0500]
check("the command-watchdog fault is reported", bool(faults), str(hb["faults"]))
if faults:
    dt = faults[0]["t"] - last_cmd
    print(f"heartbeat loss: last setpoint at t={last_cmd:.2f} s, watchdog fault at t={faults[0]['t']:.2f} s ({dt * 1000:.0f} ms)")
    check("safe stop within the watchdog time + 1 period (0.51 s)", 0.0 < dt <= 0.51 + 1e-9, f"{dt}")
rows = list(csv.DictReader(open(f"{d}/vm/hb/timeseries.csv")))
tail = rows[-50:]
check("the wheels have stopped at the end", all(abs(float(r["v_mps"])) < 0.01 for r in tail),
      str([r["v_mps"] for r in tail[-3:]]))
check("the posture is held (height within 1 cm of its setpoint)",
      all(abs(float(r["height_m"]) - float(r["height_cmd_m"])) < 0.01 for r in tail))
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
