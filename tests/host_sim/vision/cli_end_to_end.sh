#!/usr/bin/env bash
# The real programs end to end: mht_synth_camera makes a sequence (with the pan-tilt unit
# following), mht_tracker tracks it with the recorded pan, and malformed input exits 2 with a
# message. Usage: cli_end_to_end.sh MHT_SYNTH_CAMERA MHT_TRACKER
set -uo pipefail
synth=$1
tracker=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }

"$synth" --out "$work/seq" --path lateral --range-from 2 --bearing-amplitude 45 --duration 2 --fps 15 \
    --distractors 3 --pan-follow >/dev/null
check "synth writes frames" '[ "$(ls "$work/seq"/frame_*.png | wc -l)" -eq 30 ]'
check "synth writes intrinsics" '[ -s "$work/seq/intrinsics.json" ]'

"$tracker" track --images "$work/seq" --intrinsics "$work/seq/intrinsics.json" --ball-radius 0.1 \
    --ball-hue 15 --pan-log "$work/seq/ground_truth.csv" --csv "$work/m.csv" --can-log "$work/can.log" 2>/dev/null
check "track exits 0" '[ $? -eq 0 ]'
check "csv header" '[ "$(head -1 "$work/m.csv")" = "frame,t,range_m,bearing_deg,pan_deg,quality" ]'
check "csv rows" '[ "$(tail -n +2 "$work/m.csv" | wc -l)" -eq 30 ]'
check "candump log" '[ "$(grep -c " vcan0 210#[0-9A-F]\{16\}$" "$work/can.log")" -eq 30 ]'
# Bearing (pan + pixel) within 0.5 deg of the truth, and the unit did pan, on every measured frame.
check "bearing with pan" 'paste -d, "$work/seq/ground_truth.csv" "$work/m.csv" | awk -F, "NR > 1 && \$19 > 0 { n++; e = \$5 - \$17; if (e < 0) e = -e; if (e > 0.5) bad++; p = \$6 < 0 ? -\$6 : \$6; if (p > maxpan) maxpan = p } END { exit !(n >= 28 && bad == 0 && maxpan > 20) }"'

# JPEG frames read the same way.
"$synth" --out "$work/jpg" --path approach --duration 1 --fps 10 --format jpg >/dev/null
"$tracker" track --images "$work/jpg" --intrinsics "$work/jpg/intrinsics.json" --ball-radius 0.1 \
    --ball-hue 15 --fps 10 --csv "$work/j.csv" 2>/dev/null
check "jpeg folder" '[ "$(awk -F, "NR > 1 && \$6 > 0" "$work/j.csv" | wc -l)" -eq 10 ]'

mkdir -p "$work/empty"
"$tracker" track --images "$work/empty" --intrinsics "$work/seq/intrinsics.json" --ball-radius 0.1 \
    --ball-hue 15 --csv "$work/x.csv" 2>"$work/err"
check "empty folder exits 2" '[ $? -eq 2 ] && grep -q "holds no PNG or JPEG" "$work/err"'
"$tracker" track --images "$work/seq" --intrinsics "$work/none.json" --ball-radius 0.1 \
    --ball-hue 15 --csv "$work/x.csv" 2>"$work/err"
check "missing intrinsics exits 2" '[ $? -eq 2 ] && grep -q "cannot read intrinsics file" "$work/err"'
mkdir -p "$work/bad" && echo garbage >"$work/bad/frame.png"
"$tracker" track --images "$work/bad" --intrinsics "$work/seq/intrinsics.json" --ball-radius 0.1 \
    --ball-hue 15 --csv "$work/x.csv" 2>"$work/err"
check "unreadable image exits 2" '[ $? -eq 2 ] && grep -q "cannot read image" "$work/err"'
exit $fail
