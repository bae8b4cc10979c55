#!/usr/bin/env bash
# The bus attacker against the firmware on vcan0, inside the vcan VM (tools/vcan-vm), issue 18's
# "Done when": mht_bus_attacker (host_sim/can/bus_attacks.hpp) tries items 3, 4, 5, 6, 7 and 10
# against mht_fw_host running in real time (IDLE, the development key), each attack judged
# from the firmware's answers on the bus, with a genuine console whose commands must still work:
#  - forge-session (5): forged FirmwareAuthSession frames for the next epoch and a counter far
#    ahead, every 2 ms; the console must sign for the firmware's epoch and 4/4 writes apply;
#  - inject-before-tag (6): a frame under the command's ID between a ParamWrite and its tag
#    (the genuine value applies), the pair replayed later (refused), a tag 20 ms late (refused);
#  - read-flood (10): 10 000 ParamReads/s while the console writes: 5/5 writes apply;
#  - guess-tags (7): random tags at bus rate for 3 s: at most 8 per lockout cycle verified,
#    the alarm latched, nothing applied, the console taken again after the lockout;
#  - forge-voltage (4): after each genuine JointVoltageCmd_FL the attacker's 12 V frame with the
#    next freshness, then replays (at once, 1-2 s later): the joint nodes' check (as mht_plant
#    runs it) takes none of them and still takes the genuine next frame;
#  - forge-leader (4): a genuine vision node's LeaderMeasurement every 33 ms, each followed by a
#    forged one and a replay: FirmwareFrameAuth counts only the genuine ones accepted;
#  - estop-block (3): each genuine ESTOP followed by the attacker's counter + 2: none refused.
# Passes when every attack is refused (mht_bus_attacker exit 0).
#   MHT_BIN_DIR=build/host/bin tests/host_sim/can/hil_bus_attacks.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo"  # the guest runs COMMAND in this folder
export MHT_BIN_DIR=${MHT_BIN_DIR:-$repo/build/host/bin}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hil_bus_attacks.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

guest="
\$MHT_BIN_DIR/mht_fw_host --can vcan0 --clock realtime &
fw=\$!
for i in \$(seq 20); do \$MHT_BIN_DIR/mht_ctl --can vcan0 status >/dev/null 2>&1 && break; done
\$MHT_BIN_DIR/mht_ctl --can vcan0 status || exit 3
\$MHT_BIN_DIR/mht_bus_attacker --can vcan0
status=\$?
\$MHT_BIN_DIR/mht_ctl --can vcan0 status
kill \$fw
wait \$fw
exit \$status
"
vcan_vm --smp 2 --timeout 300 --out "$scratch/vm" -- bash -c "$guest" >"$scratch/vm.txt" 2>&1
status=$?
cat "$scratch/vm.txt"
if [ "$status" -eq 0 ]; then
    echo "1 passed, 0 failed"
else
    echo "FAIL an attack got through, or the VM run failed (guest exit $status)"
    echo "0 passed, 1 failed"
    exit 1
fi
