#!/usr/bin/env bash
# mht_tracker --can on a real SocketCAN interface: inside the vcan VM (tools/vcan-vm) the
# tracker tracks a synthetic sequence and sends LeaderMeasurement frames on vcan0 while
# candump records them; one 0x210 frame per camera frame, 8 bytes each, quality > 0 (no --key:
# unsigned, MAC and freshness 0). Then with the firmware (mht_fw_host, the development key) on
# the bus, `--key` with that key: the tracker says it synced, its frames carry a MAC, and the
# firmware's FirmwareFrameAuth counts every one of them accepted and none forged or replayed.
# Usage: vision_can_vm.sh MHT_SYNTH_CAMERA MHT_TRACKER
set -uo pipefail
repo=$(cd "$(dirname "$0")/../../.." && pwd)
synth=$1
tracker=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/vision_can_vm.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/out"

# The guest sees the checkout, /usr, /etc and /out (= $work/out), not the host's /tmp.
"$synth" --out "$work/out/seq" --path approach --duration 1 --fps 20 >/dev/null || { echo "FAIL synth"; exit 1; }
# The signed run's: longer, as the tracker sends one frame per firmware tick (10 ms) after the
# first FreshnessSync (within 100 ms) and tracks an image folder faster than that.
"$synth" --out "$work/out/seq2" --path approach --duration 4 --fps 30 >/dev/null || { echo "FAIL synth"; exit 1; }
guest_script="
set -e
candump -L vcan0 >/out/candump.log &
dump=\$!
# candump may not have bound its socket yet: probe until it has logged a frame.
for i in \$(seq 100); do
    cansend vcan0 7FF#00
    grep -q '7FF#00' /out/candump.log 2>/dev/null && break
    sleep 0.1
done
'$tracker' track --images /out/seq --intrinsics /out/seq/intrinsics.json --ball-radius 0.1 \
    --ball-hue 15 --csv /out/m.csv --can vcan0
sleep 0.5
kill -INT \$dump
wait \$dump || true
# Signed: the firmware on the bus, then the tracker with its key.
bin=\$(dirname '$tracker')
\$bin/mht_fw_host --can vcan0 --clock realtime >/out/fw.txt 2>&1 &
fw=\$!
for i in \$(seq 20); do \$bin/mht_ctl --can vcan0 status >/dev/null 2>&1 && break; done
candump -L vcan0 >/out/signed.log &
dump=\$!
sleep 0.3
printf '# development key\\n6d68742d6465762d6b65792d73696d21\\n' >/out/dev.key
'$tracker' track --images /out/seq2 --intrinsics /out/seq2/intrinsics.json --ball-radius 0.1 \
    --ball-hue 15 --csv /out/m2.csv --can vcan0 --key /out/dev.key 2>/out/signed.err
sleep 0.5
kill -INT \$dump
wait \$dump || true
kill \$fw
wait \$fw || true
"
"$repo/tools/vcan-vm" --out "$work/out" --timeout 300 -- bash -c "$guest_script"
status=$?
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
check "tracker in the VM exits 0" '[ $status -eq 0 ]'
check "20 LeaderMeasurement frames on vcan0" '[ "$(grep -c " vcan0 210#[0-9A-F]\{16\}$" "$work/out/candump.log")" -eq 20 ]'
# Quality: bits 55..58 (byte 6's top bit, byte 7's low 3 bits) > 0; MAC and freshness (bytes
# 0..2, byte 3's low nibble) are 0 (unsigned).
check "quality and unsigned" 'grep " vcan0 210#" "$work/out/candump.log" | awk -F"#" "{ d = \$2; b6 = index(\"0123456789ABCDEF\", substr(d, 13, 1)) - 1; b7 = (index(\"0123456789ABCDEF\", substr(d, 15, 1)) - 1) * 16 + index(\"0123456789ABCDEF\", substr(d, 16, 1)) - 1; q = int(b6 / 8) + (b7 % 8) * 2; if (q == 0 || substr(d, 1, 6) != \"000000\" || substr(d, 8, 1) != \"0\") bad++; n++ } END { exit !(n == 20 && bad == 0) }"'
check "signed run: the tracker synced" 'grep -q "synced to the firmware on vcan0" "$work/out/signed.err"'
signed=$(grep -c " vcan0 210#" "$work/out/signed.log")
echo "signed run: $signed LeaderMeasurement frames; tracker: $(tr '\n' ' ' <"$work/out/signed.err")"
check "signed run: at least 5 LeaderMeasurement frames, each with a MAC" '[ "$signed" -ge 5 ] && ! grep " vcan0 210#" "$work/out/signed.log" | grep -q "#000000"'
# FirmwareFrameAuth (0x405), little-endian bits: leader_forged 1..10, leader_replayed 11..20,
# leader_accepted 21..36; the last one sent after the tracker ended.
auth=$(grep " vcan0 405#" "$work/out/signed.log" | tail -1 | sed 's/.*#//')
read -r forged replayed accepted < <(python3 -c "import sys; v = int.from_bytes(bytes.fromhex(sys.argv[1]), 'little'); print((v >> 1) & 1023, (v >> 11) & 1023, (v >> 21) & 65535)" "${auth:-00}")
echo "FirmwareFrameAuth: accepted $accepted, forged $forged, replayed $replayed"
check "signed run: the firmware accepted every frame (forged 0, replayed 0)" '[ "$accepted" = "$signed" ] && [ "$forged" = 0 ] && [ "$replayed" = 0 ]'
exit $fail
