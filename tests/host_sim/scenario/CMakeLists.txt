# Tests of host_sim/scenario/ (they link the simulator library).
mht_add_tests(LABEL unit LINK mht_sim_core)
