find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GoogleTest)

# One executable per test file: `ctest -R <file stem>` runs one file's tests. The folders
# mirror the sources (tests/firmware/<folder>/ tests firmware/<folder>/, tests/hal/k64f/,
# tests/host_sim/<folder>/) and each registers its own:
#   mht_add_tests(LABEL label [LINK library...])   every *_test.cpp of the folder
function(mht_add_tests)
    cmake_parse_arguments(T "" "LABEL" "LINK" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
    foreach(src ${sources})
        get_filename_component(name ${src} NAME_WE)
        add_executable(${name} ${src})
        target_link_libraries(${name} PRIVATE mht_firmware GTest::gtest_main Eigen3::Eigen
                                              mht_test_support ${T_LINK})
        gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
                             PROPERTIES LABELS ${T_LABEL})
    endforeach()
endfunction()

add_library(mht_test_support INTERFACE)
target_include_directories(mht_test_support INTERFACE ${PROJECT_SOURCE_DIR})

foreach(dir firmware/math firmware/robot firmware/control firmware/estimation firmware/can
            firmware/security firmware/params firmware/app firmware/reference hal/k64f
            host_sim/plant host_sim/sim host_sim/faults host_sim/scenario host_sim/app host_sim/can)
    add_subdirectory(${dir})
endforeach()

# Nothing in the firmware library allocates, throws or reaches for the C++ runtime.
add_test(NAME firmware_links_no_allocation
         COMMAND ${PROJECT_SOURCE_DIR}/tests/check_no_allocation.sh $<TARGET_FILE:mht_core>
                 $<TARGET_FILE:mht_control> $<TARGET_FILE:mht_io> $<TARGET_FILE:mht_params>
                 $<TARGET_FILE:mht_firmware>)
set_tests_properties(firmware_links_no_allocation PROPERTIES LABELS unit)

# The layers' include direction (tools/check-layering), and proof that it rejects an upward
# include planted in a copy of the tree.
add_test(NAME layering_check COMMAND ${PROJECT_SOURCE_DIR}/tools/check-layering)
add_test(NAME layering_check_rejects_upward_include
         COMMAND ${PROJECT_SOURCE_DIR}/tests/layering/check_layering_rejects.sh)
set_tests_properties(layering_check layering_check_rejects_upward_include PROPERTIES LABELS unit)

add_subdirectory(bench)
add_subdirectory(can)
add_subdirectory(params)

# Tests that boot the vcan virtual machine (tools/vcan-vm) run once, in the plain host build:
# under the sanitizer build they would only repeat the same guest work.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    add_test(NAME vcan_vm_smoke COMMAND ${PROJECT_SOURCE_DIR}/tests/vm/vcan_smoke.sh)
    set_tests_properties(vcan_vm_smoke PROPERTIES LABELS vm TIMEOUT 900 RUN_SERIAL TRUE)
endif()
add_subdirectory(fuzz)

# Behaviour guard (issue 16): every scenario x calibration x controller (seed 1) and the fault
# table's runs give byte-identical metrics.json (less wall_time_s) and timeseries.csv to the
# digests in tests/digests/behaviour.sha256. Re-record after a meant change: tools/record-digests
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME behaviour_digests
         COMMAND ${PROJECT_SOURCE_DIR}/tools/record-digests --check --sim $<TARGET_FILE:mht_sim>)
add_test(NAME behaviour_digests_detect_change
         COMMAND ${PROJECT_SOURCE_DIR}/tests/digests/check_digests_detects_change.sh $<TARGET_FILE:mht_sim>)
set_tests_properties(behaviour_digests behaviour_digests_detect_change PROPERTIES LABELS scenario TIMEOUT 300)
