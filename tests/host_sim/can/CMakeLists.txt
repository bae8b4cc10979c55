# Tests of host_sim/can/ that need no bus (the VM-based HIL scripts are registered by
# host_sim/can/CMakeLists.txt).
mht_add_tests(LABEL unit LINK mht_can_host)
