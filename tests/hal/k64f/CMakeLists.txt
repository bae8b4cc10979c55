# Tests of hal/k64f/ on the host (the FTFE driver against a model of the controller).
mht_add_tests(LABEL unit)
