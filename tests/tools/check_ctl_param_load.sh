#!/usr/bin/env bash
# mht_ctl_param_load_checks_file: `mht_ctl param load FILE` takes the parameter file tools/tune
# writes (the format of mht_sim --params) and refuses a bad one before the bus is opened:
# exit 2 naming the file, line and field. (Writing it over the bus is param set's path,
# value by value, with its read-back check: the vcan VM test exercises that.)
set -euo pipefail
ctl=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
printf '{\n  "enh.kp_x": 3.5,\n  "enh.kp_y": 4.0\n}\n' > "$work/good.json"
printf '{\n  "enh.kp_x": 3.5,\n  "enh.kp_y": 99\n}\n' > "$work/range.json"
printf '{\n  "enh.kp_x": 3.5,\n  "enh.no_such": 1\n}\n' > "$work/name.json"
expect() {  # expect STATUS PATTERN ARGS...
    local want=$1 pattern=$2; shift 2
    set +e; out=$("$ctl" "$@" 2>&1); rc=$?; set -e
    [ "$rc" -eq "$want" ] || { echo "mht_ctl $*: exit $rc, expected $want: $out"; exit 1; }
    grep -q -- "$pattern" <<<"$out" || { echo "mht_ctl $*: '$out' lacks '$pattern'"; exit 1; }
}
# A good file passes every check: the only complaint left is the missing bus.
expect 2 "--can IFACE is required" param load "$work/good.json"
expect 2 "range.json:3: field 'enh.kp_y': 99 is outside \[0, 20\]" param load "$work/range.json"
expect 2 "name.json:3: field 'enh.no_such'" param load "$work/name.json"
expect 2 "cannot open" param load "$work/missing.json"
expect 2 "needs a FILE" param load
echo "param load: good file accepted, bad range/name/missing file refused with file:line:field"
