# Fixed-point vs an independent Eigen/double implementation of the laws (label reference).
mht_add_tests(LABEL reference)
