#!/usr/bin/env bash
# tools/check-layering must fail on an upward include: in a copy of firmware/ and hal/, a
# control law includes the app's control step (control -> app), and a storage file includes a
# host header. Both must be named with file:line; the unmodified copy must pass.
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$repo/firmware" "$repo/hal" "$tmp/"
"$repo/tools/check-layering" --root "$tmp" || { echo "FAIL: the unmodified copy does not pass"; exit 1; }
echo '#include "firmware/app/control_step.hpp"' >>"$tmp/firmware/control/joint_pid.hpp"
echo '#include "host_sim/sim/sim_session.hpp"' >>"$tmp/firmware/storage/record.hpp"
line_pid=$(wc -l <"$tmp/firmware/control/joint_pid.hpp")
line_rec=$(wc -l <"$tmp/firmware/storage/record.hpp")
out=$("$repo/tools/check-layering" --root "$tmp"); rc=$?
echo "$out"
[[ $rc -eq 1 ]] || { echo "FAIL: expected exit 1 on an upward include, got $rc"; exit 1; }
grep -q "^firmware/control/joint_pid.hpp:$line_pid: control layer includes firmware/app/control_step.hpp (app layer)" <<<"$out" ||
    { echo "FAIL: the control -> app include is not named"; exit 1; }
grep -q "^firmware/storage/record.hpp:$line_rec: includes host/test code" <<<"$out" ||
    { echo "FAIL: the host include is not named"; exit 1; }
echo "ok: upward and host includes are rejected and named"
