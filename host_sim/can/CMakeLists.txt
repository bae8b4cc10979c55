# Hardware-in-the-loop over SocketCAN (host_sim/can/README.md): the host firmware HAL and
# mht_fw_host, the plant as CAN nodes (mht_plant), the operator console (mht_ctl), the
# candump -L logger and the in-memory bus. Linux only (SocketCAN).
add_library(mht_can_host STATIC socketcan_bus.cpp candump_log.cpp plant_node.cpp plant_channel.cpp
            in_process_bus.cpp command_key.cpp command_signer.cpp boot_report_text.cpp)
target_include_directories(mht_can_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mht_can_host PUBLIC mht_firmware mht_sim_core PRIVATE mht_host_warnings)

# mht_fw_host: run_app() on the SocketCAN HAL (an object library, so the HAL's symbols are
# linked whatever the static-library order).
add_library(mht_socketcan_hal OBJECT socketcan_hal.cpp)
target_link_libraries(mht_socketcan_hal PRIVATE mht_can_host mht_flash_emulator mht_host_warnings)
add_executable(mht_fw_host mht_fw_host_main.cpp $<TARGET_OBJECTS:mht_socketcan_hal>)
target_link_libraries(mht_fw_host PRIVATE mht_can_host mht_flash_emulator mht_firmware mht_cli mht_host_warnings)

add_executable(mht_plant mht_plant_main.cpp)
target_link_libraries(mht_plant PRIVATE mht_formation_setup mht_can_host mht_sim_core mht_cli mht_host_warnings)
# --plant mujoco as in mht_sim (host_sim/mujoco/plant_selection.hpp), when the build has MuJoCo.
if(TARGET mht_mujoco)
    target_link_libraries(mht_plant PRIVATE mht_mujoco)
    target_compile_definitions(mht_plant PRIVATE MHT_WITH_MUJOCO)
endif()

add_executable(mht_ctl mht_ctl_main.cpp ctl_param_commands.cpp operator_console.cpp)
# mht_sim_core for the parameter file reader (param load: the format of mht_sim --params).
target_link_libraries(mht_ctl PRIVATE mht_can_host mht_sim_core mht_firmware mht_cli mht_host_warnings)

# mht_bus_attacker: the CAN attacks of issue 18 against a running firmware (hil_bus_attacks).
add_executable(mht_bus_attacker mht_bus_attacker_main.cpp bus_attacks.cpp frame_auth_attacks.cpp operator_console.cpp)
target_link_libraries(mht_bus_attacker PRIVATE mht_can_host mht_firmware mht_cli mht_host_warnings)

# HIL tests: each boots the vcan VM (tools/vcan-vm) and runs tests/host_sim/can/*.sh inside it. Once,
# in the plain build (a sanitizer build's binaries would need their runtime in the guest).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    file(GLOB hil_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/host_sim/can/hil_*.sh)
    foreach(script ${hil_tests})
        get_filename_component(name ${script} NAME_WE)
        add_test(NAME ${name} COMMAND ${script})
        # One VM at a time, alone: real-time runs under TCG need the cores to themselves.
        set_tests_properties(${name} PROPERTIES LABELS vm TIMEOUT 600 RUN_SERIAL TRUE
            ENVIRONMENT "MHT_BIN_DIR=$<TARGET_FILE_DIR:mht_fw_host>;MHT_SIM=$<TARGET_FILE:mht_sim>")
    endforeach()
endif()
