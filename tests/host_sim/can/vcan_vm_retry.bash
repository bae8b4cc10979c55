# Sourced by the HIL test scripts (not a test itself: the CMake glob takes only hil_*.sh).
# vcan_vm ARGS...: tools/vcan-vm, booted once more when the VM did not come up. Under TCG on a
# loaded machine the guest occasionally fails to boot (e.g. a kernel panic on the IO-APIC timer
# check); vcan-vm then exits 125 without running COMMAND, which says nothing about the test.
# Needs $repo (the checkout).
vcan_vm() {
    "$repo/tools/vcan-vm" "$@"
    local st=$?
    if [ "$st" -eq 125 ]; then
        echo "vcan-vm: the VM did not come up (125); booting it once more" >&2
        "$repo/tools/vcan-vm" "$@"
        st=$?
    fi
    return "$st"
}

# vcan_vm_or_fail LABEL LOG ARGS...: vcan_vm ARGS with its output kept in LOG and then shown;
# prints LABEL with the VM's wall time (boot included) and the guest's exit status, and ends
# the test as failed when that status is not 0.
vcan_vm_or_fail() {
    local label=$1 log=$2 t0 t1 st
    shift 2
    t0=$(date +%s%N)
    vcan_vm "$@" >"$log" 2>&1
    st=$?
    t1=$(date +%s%N)
    cat "$log"
    echo "$label: $(( (t1 - t0) / 1000000 )) ms, guest exit $st"
    [ "$st" -eq 0 ] || { echo "FAIL the VM run"; echo "0 passed, 1 failed"; exit 1; }
}
