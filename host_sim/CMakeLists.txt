# Host programs: in-process and SocketCAN HALs, plants, sensors, scenarios, CLIs.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Host code: warnings on, but not the firmware's -Werror contract (it is not MCU code).
add_library(mht_host_warnings INTERFACE)
target_compile_options(mht_host_warnings INTERFACE -Wall -Wextra -Wshadow)

# JSON files compiled into the programs as {"name", R"(text)"} rows: TEMPLATE's @VAR@ gets
# the rows of DIR/*.json, written to OUTPUT. Editing a file re-runs CMake.
function(mht_embed_json dir template var output)
    file(GLOB files CONFIGURE_DEPENDS ${dir}/*.json)
    set(${var} "")
    foreach(file ${files})
        get_filename_component(name ${file} NAME_WE)
        file(READ ${file} text)
        string(APPEND ${var} "    {\"${name}\", R\"mhtjson(${text})mhtjson\"},\n")
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    endforeach()
    configure_file(${template} ${output} @ONLY)
endfunction()
# The built-in scenarios (`--scenario NAME` works from any directory) and plant calibrations.
mht_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/scenarios scenario/builtin_scenarios.cpp.in
               MHT_BUILTIN_SCENARIOS ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp)
mht_embed_json(${CMAKE_CURRENT_SOURCE_DIR}/plant/calibrations plant/builtin_calibrations.cpp.in
               MHT_BUILTIN_CALIBRATIONS ${CMAKE_CURRENT_BINARY_DIR}/builtin_calibrations.cpp)

# Plant, sensors, scenarios, metrics and outputs: everything but the HAL and main().
add_library(mht_sim_core STATIC
    plant/terrain.cpp
    plant/calibration.cpp
    plant/calibration_file.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_calibrations.cpp
    plant/hydraulic_actuator.cpp
    plant/chassis_contact.cpp
    plant/skid_steer_plant.cpp
    plant/height_field.cpp
    plant/height_map.cpp
    plant/terrain_distance.cpp
    plant/ground_truth.cpp
    plant/kinematic_ground_truth.cpp
    scenario/json_locate.cpp
    scenario/leader_path.cpp
    scenario/scenario_json.cpp
    scenario/leader_csv.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp
    sim/sim_session.cpp
    sim/metrics.cpp
    sim/param_overrides.cpp
    sim/run_outputs.cpp
    sim/run_output_writer.cpp
    sim/formation_geometry.cpp
    sim/formation_spec.cpp
    sim/formation_metrics.cpp
    sim/formation_world.cpp
    faults/fault_spec_parser.cpp
    faults/fault_plan.cpp
    faults/leader_fault_filter.cpp
    faults/frame_loss.cpp)
target_include_directories(mht_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
# The built-in scenarios' height maps stay CSV files in the source tree.
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/builtin_scenarios.cpp PROPERTIES
    COMPILE_DEFINITIONS "MHT_BUILTIN_SCENARIO_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/scenarios\"")
target_link_libraries(mht_sim_core PUBLIC mht_firmware Eigen3::Eigen nlohmann_json::nlohmann_json
                                   PRIVATE mht_host_warnings)

# mht_sim: run_app() from the firmware against the in-process HAL. The HAL is an object
# library so its symbols are linked whatever the static-library order.
add_library(mht_sim_hal OBJECT sim/sim_hal.cpp)
target_link_libraries(mht_sim_hal PRIVATE mht_sim_core mht_host_warnings)
# A formation run's set-up and results, shared by mht_sim and mht_plant (app/formation_setup.hpp).
add_library(mht_formation_setup STATIC app/formation_setup.cpp)
target_link_libraries(mht_formation_setup PUBLIC mht_sim_core mht_cli mht_vision_sim PRIVATE mht_host_warnings)
# Running a formation's Apps in process ticks several Apps through the same HAL: it lives
# with the HAL, not in the core library the unit tests link without one.
add_executable(mht_sim app/mht_sim_main.cpp app/formation_run.cpp sim/formation_in_process.cpp $<TARGET_OBJECTS:mht_sim_hal>)
target_link_libraries(mht_sim PRIVATE mht_formation_setup mht_sim_core mht_firmware CLI11::CLI11 mht_host_warnings)

# tests/bench/sim_bench.cpp needs the simulator library; tests/bench links only the firmware,
# so link it here once the whole tree has been read (the bench targets are created later).
# The tests of host_sim/<folder>/ link it themselves (tests/host_sim/<folder>/CMakeLists.txt).
function(mht_link_sim_tests)
    if(TARGET sim_bench)
        target_link_libraries(sim_bench PRIVATE mht_sim_core)
        add_dependencies(sim_bench mht_sim)
        target_compile_definitions(sim_bench PRIVATE MHT_SIM_PATH="$<TARGET_FILE:mht_sim>")
    endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL mht_link_sim_tests)

add_subdirectory(cli)
target_link_libraries(mht_sim PRIVATE mht_cli)
# Closed-loop scenario tests (they run mht_sim and read metrics.json): tests/host_sim/app/.
add_subdirectory(vision)

# The MuJoCo plant (--plant mujoco), its tests and benchmark: host_sim/mujoco/CMakeLists.txt.
add_subdirectory(mujoco)
add_subdirectory(can)
# The in-process HAL moves its inputs and outputs over the in-memory CAN bus (host_sim/can).
target_link_libraries(mht_sim_hal PRIVATE mht_can_host)
target_link_libraries(mht_sim PRIVATE mht_can_host)
add_subdirectory(flash_emulator)
