# Tests of host_sim/can/ that run on the host (the hil_*.sh scripts here run in the vcan VM:
# host_sim/can/CMakeLists.txt registers them).
mht_add_tests(LABEL unit LINK mht_can_host)
