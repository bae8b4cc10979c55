# The tuning tools (issue 20), Debian's python3 (the one tools/setup installs NLopt and Dask for):
#   path_generator        tools/paths: limits, determinism per seed, disjoint sets, a file mht_sim runs
find_program(MHT_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME path_generator
         COMMAND ${MHT_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/path_generator_test.py $<TARGET_FILE:mht_sim>)
set_tests_properties(path_generator PROPERTIES LABELS unit TIMEOUT 60)
#   tune_two_workers      tools/tune against dask-scheduler + two dask-worker processes: a tiny
#                         tuning whose params.json runs in mht_sim and scores what it claims
add_test(NAME tune_two_workers
         COMMAND ${MHT_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_tune.py $<TARGET_FILE:mht_sim>
                 ${CMAKE_CURRENT_BINARY_DIR}/tune_two_workers)
set_tests_properties(tune_two_workers PROPERTIES LABELS scenario TIMEOUT 300)
#   mht_ctl_param_load_checks_file   `mht_ctl param load FILE` accepts tools/tune's file format,
#                                    refuses a bad file naming file, line and field
add_test(NAME mht_ctl_param_load_checks_file
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_ctl_param_load.sh $<TARGET_FILE:mht_ctl>
                 ${CMAKE_CURRENT_BINARY_DIR}/ctl_param_load)
set_tests_properties(mht_ctl_param_load_checks_file PROPERTIES LABELS unit TIMEOUT 30)
