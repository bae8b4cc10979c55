#!/usr/bin/env bash
# can-utils interop with the firmware on vcan0, inside the vcan VM (tools/vcan-vm). The
# firmware (mht_fw_host) and the plant (mht_plant) run in real time (100 Hz wall clock, as a
# real board would); candump records the bus; canplayer and cansend inject hand-made frames whose CRC-8 is
# computed here from tools/can/README.md (not by the firmware's encoder):
#  - a corrupted-CRC ESTOP, a wrong-DLC ESTOP, a ParamRead sent twice with the same alive
#    counter (stale) and one whose counter jumps: each rejected and counted in the
#    FirmwareRxErrors frame (bad_crc, bad_length, repeated_counter, skipped_counter +1 each),
#    and the firmware stays out of ESTOP;
#  - a forged ModeRequest(Idle) (valid CRC, AuthTag with a made-up MAC) and a replayed
#    FormationSetpoint (a genuine one and its AuthTag, copied from candump's log and resent):
#    each refused and counted once in FirmwareAuthErrors (forged, replayed), never acted on;
#  - then a valid ESTOP, with no AuthTag (stopping needs no key): within 2 control periods
#    (voltage frame sets) every voltage is 0, and candump shows a FirmwareStatus frame with
#    mode ESTOP.
#   MHT_BIN_DIR=build/host/bin tests/host_sim/can/hil_interop.sh
set -uo pipefail

repo=$(cd "$(dirname "$0")/../../.." && pwd)
# shellcheck source=tests/host_sim/can/vcan_vm_retry.bash
. "$repo/tests/host_sim/can/vcan_vm_retry.bash"
cd "$repo"  # the guest runs COMMAND in this folder
export MHT_BIN_DIR=${MHT_BIN_DIR:-$repo/build/host/bin}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/hil_interop.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# Hand-made frames: CRC-8/SAE-J1850 over the ID (low byte, high byte) and data bytes 1..DLC-1.
frame() { # ID COUNTER EXTRA_HEX_BYTES [CRC_XOR]
    python3 - "$@" <<'PY'
import sys
can_id, counter, extra = int(sys.argv[1], 16), int(sys.argv[2]), bytes.fromhex(sys.argv[3])
xor = int(sys.argv[4], 16) if len(sys.argv) > 4 else 0
body = bytes([counter & 0x0F]) + extra
crc = 0xFF
for b in bytes([can_id & 0xFF, can_id >> 8]) + body:
    crc ^= b
    for _ in range(8):
        crc = ((crc << 1) ^ 0x1D) & 0xFF if crc & 0x80 else (crc << 1) & 0xFF
crc ^= 0xFF
print(f"{can_id:03X}#{crc ^ xor:02X}{body.hex().upper()}")
PY
}
estop=$(frame 000 0 '')
bad_crc=$(frame 000 0 '' 5A)
bad_dlc="000#${estop#000#}00"
param3=$(frame 321 3 00)
param9=$(frame 321 9 00)
# A forged ModeRequest(Idle): right CRC, its AuthTag (naming ID 0x300, counter bits 0xFF00)
# with a made-up MAC.
forged_mode=$(frame 300 5 01)
forged_tag="3F0#000300FFEFBEADDE"
echo "frames: estop $estop, bad CRC $bad_crc, bad DLC $bad_dlc, ParamRead $param3 twice, $param9, forged $forged_mode $forged_tag"
"$repo/tools/vcan-vm" --prepare >/dev/null || { echo "FAIL vcan-vm --prepare"; exit 1; }

guest="
# candump to the guest's RAM with a 1 MB socket buffer: writing through 9p at ~1700 frames/s
# on a loaded machine would make it drop frames; copied to /out at the end.
candump -L -r 1048576 vcan0 >/tmp/candump.log &
dump=\$!
# The firmware first, its sensor timeouts raised with mht_ctl from 125 ms to 250 ms and its
# stuck-joint and following-error times from 0.1 s and 0.15 s to 1 s and the following error
# from 3 mrad to 0.5 rad: under TCG on a loaded machine the plant process can stall for 0.2 s
# (and its socket then drops frames: a leg gets 0 V 50 ms after its last one), and the test
# is about the frames, not the VM's scheduling (JointFeedbackStale, or a commanded joint the stalled plant did not move, would latch a
# fault before the ESTOP comes).
\$MHT_BIN_DIR/mht_fw_host --can vcan0 --clock realtime &
fw=\$!
for i in \$(seq 20); do \$MHT_BIN_DIR/mht_ctl --can vcan0 status >/dev/null 2>&1 && break; done
\$MHT_BIN_DIR/mht_ctl --can vcan0 param set timeout.joints 0.25 || exit 3
\$MHT_BIN_DIR/mht_ctl --can vcan0 param set timeout.imu 0.25 || exit 3
\$MHT_BIN_DIR/mht_ctl --can vcan0 param set stuck.time 1.0 || exit 3
\$MHT_BIN_DIR/mht_ctl --can vcan0 param set follow.time 1.0 || exit 3
\$MHT_BIN_DIR/mht_ctl --can vcan0 param set follow.error 0.5 || exit 3
\$MHT_BIN_DIR/mht_plant --can vcan0 --clock realtime --scenario quarter_circle --duration 6 --out /out/rt &
hil=\$!
# Inject once candump records and both the firmware (status 400) and the plant (joint
# angles 110) are on the bus: a loaded machine can take seconds to start them in the VM.
for i in \$(seq 200); do
    grep -q ' 400#' /tmp/candump.log 2>/dev/null && grep -q ' 110#' /tmp/candump.log && break
    sleep 0.05
done
sleep 1.5
# The bad frames, the forged pair, then the replay: the newest FormationSetpoint with its
# AuthTag right after it, as recorded. One canplayer -t: in this order, each command and its
# tag back to back (no genuine command lands between them), and one process (each start takes
# a while under TCG; the plant's run must still be going when the ESTOP comes).
{ for f in $bad_crc $bad_dlc $param3 $param3 $param9 $forged_mode $forged_tag; do
      echo \"(0.000000) vcan0 \$f\"
  done
  grep -A1 ' 310#' /tmp/candump.log | grep -B1 ' 3F0#' | grep -v '^--' | tail -2; } >/tmp/inject.log
cat /tmp/inject.log
canplayer -t -I /tmp/inject.log
sleep 0.6
echo injected >/out/marker
cansend vcan0 $estop
wait \$hil
status=\$?
kill \$fw
wait \$fw
# candump under TCG can lag seconds behind the bus (its 1 MB socket buffer holds the rest):
# stop it only when its log has stopped growing, or the newest frames (the ESTOP) are lost.
last=-1
for i in \$(seq 100); do
    size=\$(stat -c %s /tmp/candump.log)
    [ \"\$size\" = \"\$last\" ] && break
    last=\$size
    sleep 0.3
done
kill \$dump
wait \$dump
cp /tmp/candump.log /out/candump.log
exit \$status
"
t0=$(date +%s%N)
vcan_vm --smp 2 --timeout 300 --out "$scratch/vm" -- bash -c "$guest" >"$scratch/vm.txt" 2>&1
status=$?
t1=$(date +%s%N)
cat "$scratch/vm.txt"
echo "VM boot + real-time run: $(( (t1 - t0) / 1000000 )) ms, guest exit $status"
[ "$status" -eq 0 ] || { echo "FAIL the VM run"; echo "0 passed, 1 failed"; exit 1; }

python3 - "$scratch/vm/candump.log" "$estop" "$bad_crc" <<'PY'
import sys
log, estop, bad_crc = sys.argv[1], sys.argv[2], sys.argv[3]
passed = failed = 0
def check(name, ok, detail=""):
    global passed, failed
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else "  " + detail))
    passed, failed = passed + ok, failed + (not ok)

frames = []  # (time, id, data)
for line in open(log):
    t, _, f = line.split()
    i, d = f.split("#")
    frames.append((float(t[1:-1]), int(i, 16), bytes.fromhex(d)))
def rx_errors(upto):
    last = [d for (t, i, d) in frames[:upto] if i == 0x401][-1]
    v = int.from_bytes(last, "little")
    names = ["unknown_id", "bad_length", "bad_crc", "repeated_counter", "skipped_counter", "out_of_range"]
    return {n: (v >> (10 * k)) & 0x3FF for k, n in enumerate(names)}
def index_of(text):
    i, d = text.split("#")
    found = [k for k, (t, fid, data) in enumerate(frames) if fid == int(i, 16) and data == bytes.fromhex(d)]
    if not found:
        print(f"FAIL {text} is not in candump's log ({len(frames)} frames)")
        print(f"{passed} passed, {failed + 1} failed")
        sys.exit(1)
    return found[0]
first_bad = index_of(bad_crc)
estop_at = index_of(estop)
before, after = rx_errors(first_bad), rx_errors(estop_at)
delta = {k: after[k] - before[k] for k in before}
print("rx errors before", before, "after", after)
for k in ["bad_crc", "bad_length", "repeated_counter", "skipped_counter"]:
    check(f"{k} counted once in FirmwareRxErrors", delta[k] == 1, str(delta))
check("no other rejection", delta["unknown_id"] == 0 and delta["out_of_range"] == 0, str(delta))
def auth_errors(upto):
    last = [d for (t, i, d) in frames[:upto] if i == 0x402][-1]
    v = int.from_bytes(last, "little")
    fields = {"state": v & 3}
    for k, n in enumerate(["forged", "replayed", "stale", "no_key", "untagged", "bad_tag"]):
        fields[n] = (v >> (2 + 10 * k)) & 0x3FF
    return fields
auth_before, auth_after = auth_errors(first_bad), auth_errors(estop_at)
auth_delta = {k: auth_after[k] - auth_before[k] for k in auth_before}
print("auth errors before", auth_before, "after", auth_after)
check("the firmware authenticates (FirmwareAuthErrors state READY)", auth_after["state"] == 1, str(auth_after))
check("the forged ModeRequest is counted once (forged)", auth_delta["forged"] == 1, str(auth_delta))
check("the replayed FormationSetpoint is counted once (replayed)", auth_delta["replayed"] == 1, str(auth_delta))
# The forged command stays held for a genuine tag that never comes, then expires: untagged.
check("the forged ModeRequest then expires once (untagged)", auth_delta["untagged"] == 1, str(auth_delta))
check("no other authentication refusal", all(auth_delta[k] == 0 for k in ["stale", "no_key", "bad_tag"]),
      str(auth_delta))
modes_between = {d[0] & 0x0F for (t, i, d) in frames[first_bad:estop_at] if i == 0x400}
print("modes/faults before the ESTOP:", sorted({(d[0] & 0x0F, hex(int.from_bytes(d[1:3], "little"))) for (t, i, d) in frames[:estop_at] if i == 0x400}))
check("the rejected frames did not stop the firmware (no ESTOP before the valid one)",
      5 not in modes_between and bool(modes_between), str(modes_between))
check("the forged ModeRequest(Idle) was not acted on (never IDLE after the injections began)",
      0 not in modes_between, str(modes_between))
# Voltage frame sets (one per control period) after the ESTOP frame.
ticks, current = [], []
for (t, i, d) in frames[estop_at + 1:]:
    if 0x100 <= i <= 0x103:
        current.append(d)
        if i == 0x103:
            ticks.append(current)
            current = []
# JointVoltageCmd: bits 0..23 MAC, 24..27 freshness, the three 12-bit voltages from bit 28
# (tools/can/README.md): a voltage set is zero when bits 28..63 are.
def volts_bits(d): return int.from_bytes(d, "little") >> 28
zero = [all(volts_bits(d) == 0 for d in tick) for tick in ticks]
live_before = any(volts_bits(d) != 0 for (t, i, d) in frames[:estop_at] if 0x100 <= i <= 0x103)
check("voltages were live before the ESTOP (posture set-up)", live_before)
last_status = [d for (t, i, d) in frames[:estop_at] if i == 0x400][-1]
check("the firmware was driving (POSTURE/FOLLOW/LEADER_LOST), no fault, when the ESTOP came",
      last_status[0] & 0x0F in (1, 2, 3) and last_status[1:3] == bytes(2), last_status.hex())
first_zero = zero.index(True) if True in zero else None
print(f"ESTOP at {frames[estop_at][0]:.6f}: first all-zero voltage set {first_zero + 1 if first_zero is not None else None} control period(s) later")
check("all voltages 0 within 2 control periods", first_zero is not None and first_zero <= 1, str(zero[:5]))
check("and 0 from then on", first_zero is not None and all(zero[first_zero:]))
status_after = [(t, d) for (t, i, d) in frames[estop_at:] if i == 0x400]
check("candump shows a FirmwareStatus frame with mode ESTOP",
      any(d[0] & 0x0F == 5 for (t, d) in status_after), str([d.hex() for t, d in status_after[:3]]))
if status_after:
    t_status = next((t for (t, d) in status_after if d[0] & 0x0F == 5), None)
    if t_status is not None:
        print(f"status says ESTOP {1000 * (t_status - frames[estop_at][0]):.1f} ms after the ESTOP frame")
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
PY
