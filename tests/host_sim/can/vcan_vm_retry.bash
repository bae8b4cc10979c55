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
