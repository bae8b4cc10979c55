# Tests of host_sim/sim/ (they link the simulator library and the in-memory CAN bus).
mht_add_tests(LABEL unit LINK mht_sim_core mht_can_host)
