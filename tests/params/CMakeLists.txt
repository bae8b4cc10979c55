# The parameter table (tools/params/params.py) against what is generated from it:
#   params_generated_in_sync          regenerates firmware/params/param_table.hpp and
#                                     PARAMETERS.md into the build dir; fails, with a diff, if
#                                     either differs from the committed file
#   mht_ctl_param_list_matches_table  `mht_ctl param list` prints every row of the table
find_program(MHT_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

add_test(NAME params_generated_in_sync
         COMMAND ${MHT_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/params/gen_params.py --check
                 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_test(NAME mht_ctl_param_list_matches_table
         COMMAND ${MHT_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/params/gen_params.py
                 --list-against $<TARGET_FILE:mht_ctl>)
set_tests_properties(params_generated_in_sync mht_ctl_param_list_matches_table
                     PROPERTIES LABELS unit)
