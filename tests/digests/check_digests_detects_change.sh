#!/usr/bin/env bash
# The behaviour guard must fail on a changed byte: flip one hex digit of one recorded digest in
# a copy of tests/digests/behaviour.sha256 and expect tools/record-digests --check to exit 1
# naming that run.
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
sim=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# Line 2 is the first run; its first digit changes (0->1, anything else->0).
awk 'NR==2 { c = substr($0,1,1); $0 = (c == "0" ? "1" : "0") substr($0,2) } { print }' \
    "$repo/tests/digests/behaviour.sha256" >"$tmp/tampered.sha256"
out=$("$repo/tools/record-digests" --check --sim "$sim" --digests "$tmp/tampered.sha256" 2>&1)
rc=$?
echo "$out"
first=$(sed -n 2p "$tmp/tampered.sha256" | cut -d' ' -f3-)
[[ $rc -eq 1 ]] || { echo "FAIL: expected exit 1 on a changed digest, got $rc"; exit 1; }
grep -qF "CHANGED metrics.json: mht_sim $first" <<<"$out" || { echo "FAIL: the changed run is not named"; exit 1; }
grep -q "tools/record-digests" <<<"$out" || { echo "FAIL: no re-record hint"; exit 1; }
echo "ok: a changed digest fails and names the run"
