#!/usr/bin/env bash
# A formation over vcan, inside the vcan VM (tools/vcan-vm): a 3-robot column
# (host_sim/formations/column3.json: each follows the one ahead at 1.5 m, 0 deg) on the
# quarter circle, seed 1 (5 s set-up, then 20 s: the leader's whole 18 s arc and its stop;
# short enough for CI, as four processes in lockstep under TCG run at a fraction of real
# time). Each robot's firmware is its own mht_fw_host on its own bus (f1 vcan0, f2 vcan1,
# f3 vcan2) and one mht_plant serves the whole world, in lockstep (tools/hil --formation).
# It must give the same metrics.json (every byte but wall_time_s's value), timeseries.csv
# and timeseries_<name>.csv for every follower, byte for byte, as the in-process run
# (mht_sim --formation, the same options): the two are one computation
# (host_sim/can/README.md, "Formations over vcan"), so nothing may differ. And each bus
# carries its own robot's firmware alone: one FirmwareStatus frame per tick on each
# (lockstep reports every tick), not two or three.
# Prints the VM's boot+test time and the lockstep real-time factor inside the VM.
#   MHT_BIN_DIR=build/host/bin MHT_SIM=build/host/bin/mht_sim tests/host_sim/can/hil_formation_column.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo" || exit 1  # the guest runs COMMAND in this folder; the formation's path is recorded as given
bin=${MHT_BIN_DIR:-$repo/build/host/bin}
sim=${MHT_SIM:-$bin/mht_sim}
export MHT_BIN_DIR=$bin
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hil_formation_column.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
formation=host_sim/formations/column3.json
run=(--scenario quarter_circle --duration 20 --formation "$formation" --seed 1)

"$sim" "${run[@]}" --out "$scratch/sim" >/dev/null || { echo "FAIL mht_sim --formation"; exit 1; }
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

# (stderr through a pipe: on the guest's console the plant would draw its progress line)
guest="
set -eo pipefail
t0=\$(date +%s%N)
tools/hil --can vcan0 --can vcan1 --can vcan2 ${run[*]} --out /out/hil 2>&1 | cat
t1=\$(date +%s%N)
echo \"guest_hil_seconds \$(( (t1 - t0) / 1000000 ))e-3\"
"
vcan_vm_or_fail "VM boot + lockstep formation run" "$scratch/vm.txt" \
    --timeout 500 --out "$scratch/vm" -- bash -c "$guest"

python3 - "$scratch" "$formation" <<'PY'
import json, re, sys
d, formation = sys.argv[1], sys.argv[2]
passed = failed = 0
def check(name, ok, detail=""):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else "  " + detail))
    passed, failed = passed + ok, failed + (not ok)

names = [f["name"] for f in json.load(open(formation))["followers"]]
sim = json.load(open(f"{d}/sim/metrics.json"))
hil = json.load(open(f"{d}/vm/hil/metrics.json"))
diff = {k: (sim.get(k), hil.get(k)) for k in set(sim) | set(hil) if k != "wall_time_s" and sim.get(k) != hil.get(k)}
check("HIL metrics.json equals the in-process run's (all but wall_time_s)", not diff, str(diff)[:2000])
def text_but_wall_time(path):
    return re.sub(r'"wall_time_s": [^,\n]*', '"wall_time_s": -', open(path).read())
check("and byte for byte but the wall_time_s value",
      text_but_wall_time(f"{d}/sim/metrics.json") == text_but_wall_time(f"{d}/vm/hil/metrics.json"))
check("both runs are the 3-robot column", [f["name"] for f in hil.get("followers", [])] == names == ["f1", "f2", "f3"],
      str(hil.get("followers")))
for csv in ["timeseries.csv"] + [f"timeseries_{n}.csv" for n in names]:
    a, b = open(f"{d}/sim/{csv}", "rb").read(), open(f"{d}/vm/hil/{csv}", "rb").read()
    check(f"HIL {csv} equals the in-process run's ({len(a)} bytes)", a == b and len(a) > 0,
          f"{len(a)} vs {len(b)} bytes")
ticks = round(hil["sim_time_s"] / 0.01)
for k, n in enumerate(names):
    lines = open(f"{d}/vm/hil/can_{n}.log").read().splitlines()
    status = sum(1 for l in lines if " 400#" in l)
    check(f"{n}'s bus vcan{k} carries its firmware alone (one FirmwareStatus per tick: {status} for {ticks} ticks)",
          all(f" vcan{k} " in l for l in lines) and ticks <= status < ticks + 100, f"{status} status frames")
print(f"lockstep formation HIL inside the VM: {hil['sim_time_s']:.1f} s simulated in {hil['wall_time_s']:.2f} s = "
      f"{hil['sim_time_s'] / hil['wall_time_s']:.1f}x real time")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
