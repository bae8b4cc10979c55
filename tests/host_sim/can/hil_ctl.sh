#!/usr/bin/env bash
# mht_ctl against the firmware (mht_fw_host, real-time clock, no plant) on vcan0 inside the
# vcan VM: status, parameter write with read-back, read, a parameter file loaded (param load),
# mode requests, ESTOP and reset,
# monitor; unknown names and out-of-range values refused with a message and exit 2.
# Then key provisioning end to end: mht_fw_host on a blank emulated flash (--flash) is
# unprovisioned (status NO_KEY, a parameter write refused), `mht_ctl --key K provision` writes
# the key and the firmware accepts commands signed with it; a second key is refused (no
# PROVISION strap); after a restart the key is loaded from flash with a new boot epoch and
# the development key's commands are refused as forged, and `mht_ctl boot` names the key by the
# fingerprint `mht_ctl key` prints. A parameter saved with `param save`
# (ParamSave) is in force after that restart.
#   MHT_BIN_DIR=build/host/bin tests/host_sim/can/hil_ctl.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo"  # the guest runs COMMAND in this folder
export MHT_BIN_DIR=${MHT_BIN_DIR:-$repo/build/host/bin}
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

guest='
bin=$MHT_BIN_DIR
passed=0 failed=0
check() { # NAME EXPECTED_STATUS PATTERN -- COMMAND...
    local name=$1 want=$2 pattern=$3; shift 4
    local out st
    out=$("$@" 2>&1); st=$?
    if [ "$st" -eq "$want" ] && printf "%s\n" "$out" | grep -Eq -- "$pattern"; then
        passed=$((passed + 1)); echo "ok   $name"
    else
        failed=$((failed + 1)); echo "FAIL $name (exit $st): $out"
    fi
}
"$bin/mht_fw_host" --can vcan0 --clock realtime &
fw=$!
sleep 1
ctl="$bin/mht_ctl --can vcan0"
check "status reports the mode and the rx counters" 0 "^mode IDLE fault 0x0000 .*rx rejected: unknown_id 0" -- $ctl status
check "param set lf.kp_x 2.5 is confirmed by the read-back" 0 "^lf.kp_x = 2.5 1/s \(read back\)" -- $ctl param set lf.kp_x 2.5
sleep 1.1
check "param get reads the new value" 0 "^lf.kp_x = 2.5 " -- $ctl param get lf.kp_x
printf "{\"enh.kp_x\": 3.25,\n \"enh.kp_y\": 4.5}\n" >/tmp/tuned.json
check "param load FILE (tools/tune params.json) writes each value with read-back" 0 "^loaded 2 parameters" -- $ctl param load /tmp/tuned.json
check "param get reads a loaded value" 0 "^enh.kp_y = 4.5 " -- $ctl param get enh.kp_y
check "param save without --flash: no parameter flash, exit 1" 1 "has no parameter flash" -- $ctl param save
check "param set out of range: message, exit 2" 2 "out of range \[0, 100\]" -- $ctl param set lf.kp_x 1000
check "param set that breaks consistency: refused by the firmware, exit 1" 1 "refused" -- $ctl param set setpoint.height_min 1.9
check "unknown parameter: message, exit 2" 2 "unknown parameter" -- $ctl param get lf.nope
check "unknown mode: message, exit 2" 2 "expected idle, posture, follow or reset" -- $ctl mode dance
check "setpoint out of range: message, exit 2" 2 "--range 50: out of range" -- $ctl set --range 50 --bearing 0
check "a formation setpoint is accepted" 0 "^mode " -- $ctl set --range 1.2 --bearing 5
check "estop: the status says ESTOP" 0 "^mode ESTOP" -- $ctl estop
sleep 0.3
check "the ESTOP is latched" 0 "^mode ESTOP" -- $ctl status
check "mode reset leaves ESTOP" 0 "^mode IDLE" -- bash -c "$ctl mode reset >/dev/null; sleep 0.3; $ctl status"
check "monitor prints one line per status frame" 0 "^ +[0-9.]+ mode IDLE.*rx rejected.*omega" -- $ctl monitor --count 3
lines=$($ctl monitor --count 3 | wc -l)
check "monitor --count 3 prints 3 lines" 0 "^3$" -- echo "$lines"
check "boot without --flash: no FirmwareBootReport, exit 1" 1 "no FirmwareBootReport" -- $ctl boot
kill $fw; wait $fw

# Key provisioning (host_sim/can/README.md).
printf "# robot key\n00112233445566778899aabbccddeeff\n" >/tmp/robot.key
printf "ffeeddccbbaa99887766554433221100\n" >/tmp/other.key
printf "0011zz\n" >/tmp/bad.key
rm -f /tmp/robot.flash
check "a malformed key file: message naming it, exit 2" 2 "/tmp/bad.key:1: .z. is not a hex digit" -- $ctl --key /tmp/bad.key status
"$bin/mht_fw_host" --can vcan0 --clock realtime --flash /tmp/robot.flash &
fw=$!
sleep 1
kctl="$bin/mht_ctl --can vcan0 --key /tmp/robot.key"
check "a blank flash: unprovisioned, the status says NO_KEY" 0 "auth NO_KEY epoch 1 " -- $kctl status
check "unprovisioned: no session verifies, so nothing is signed, exit 1" 1 "does not verify with this key" -- $kctl param set lf.kp_x 3.5
check "unprovisioned: the value is unchanged (the default)" 0 "^lf.kp_x = 0.98" -- $kctl param get lf.kp_x
check "mht_ctl provision writes the key and the firmware accepts it" 0 "^provisioned: .*0x[0-9A-F]{8}" -- $kctl provision
check "a signed parameter write is now confirmed by the read-back" 0 "^lf.kp_x = 3.5 1/s \(read back\)" -- $kctl param set lf.kp_x 3.5
check "param save writes the set in force to flash" 0 "^saved; parameter store: stored, sequence 1$" -- $kctl param save
check "a second key without the PROVISION strap is refused, exit 1" 1 "does not accept this key" -- $bin/mht_ctl --can vcan0 --key /tmp/other.key provision
check "ESTOP needs no key" 0 "^mode ESTOP" -- $bin/mht_ctl --can vcan0 --key /tmp/other.key estop
kill $fw; wait $fw
"$bin/mht_fw_host" --can vcan0 --clock realtime --flash /tmp/robot.flash &
fw=$!
sleep 1
# Epoch 1: the unprovisioned boot; 2: bound to the key by provisioning; 3: this boot.
check "after a restart: the key from flash, a new boot epoch" 0 "auth READY epoch 3 " -- $kctl status
check "after a restart: the saved parameter is in force" 0 "^lf.kp_x = 3.5 " -- $kctl param get lf.kp_x
check "param store reports the record loaded at boot" 0 "^parameter store: stored, sequence 1$" -- $kctl param store
fp=$($kctl key | grep -o "0x[0-9A-F]*")
check "mht_ctl boot: the reset reason and the installed key by the fingerprint mht_ctl key prints" 0 "^last reset: power-on .* \| key: present, fingerprint $fp \| provision strap: not set$" -- $kctl boot
check "the development key is refused on this robot (its session does not verify), exit 1" 1 "does not verify with this key" -- $ctl param set lf.kp_x 4.5
check "and the value is unchanged" 0 "^lf.kp_x = 3.5 " -- $kctl param get lf.kp_x
kill $fw; wait $fw
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
'
t0=$(date +%s%N)
vcan_vm --timeout 300 -- bash -c "$guest"
status=$?
echo "VM boot + mht_ctl checks: $(( ($(date +%s%N) - t0) / 1000000 )) ms"
exit "$status"
