# Closed-loop scenario tests: each runs mht_sim (the real program, CLI and exit codes) on a
# manoeuvre and checks its metrics.json.
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        MHT_SIM_PATH="$<TARGET_FILE:mht_sim>"
        MHT_BIN_DIR="$<TARGET_FILE_DIR:mht_sim>"
        MHT_SCENARIO_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
        MHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} mht_sim mht_plant mht_fw_host mht_ctl mht_tracker mht_synth_camera)
    # The false-alarm sweep runs 360 mht_sim runs, two at a time (~3-4 min on two free cores).
    set(timeout 300)
    set(label scenario)
    if(name STREQUAL "following_error_sweep_test")
        set(timeout 900)
    endif()
    # "long" instead of "scenario": minutes of closed-loop runs each (the sweep, the multi-robot
    # runs). tools/test runs them in the host build only; under the sanitizers they would double
    # CI's time while the code they drive is what the "scenario" tests already run there. One
    # label: gtest_discover_tests spreads a list over the property arguments.
    if(name STREQUAL "following_error_sweep_test" OR name STREQUAL "formation_test")
        set(label long)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endforeach()
# The sweep takes the scenario and calibration lists from the simulator library, so a new
# built-in scenario joins it by itself.
target_link_libraries(following_error_sweep_test PRIVATE mht_sim_core)

# tools/calibrate-twin evaluates the calibration files as they are against the paper's targets
# (one seed, no search): the tool, NLopt's import and the report it writes.
add_test(NAME calibrate_twin_evaluate
         COMMAND ${PROJECT_SOURCE_DIR}/tests/host_sim/app/check_calibrate_twin.sh
                 ${PROJECT_SOURCE_DIR}/tools/calibrate-twin $<TARGET_FILE:mht_sim> ${CMAKE_CURRENT_BINARY_DIR}/calibrate-twin)
set_tests_properties(calibrate_twin_evaluate PROPERTIES LABELS scenario TIMEOUT 120)
