# The firmware's sources by layer (tools/check-layering states the layers and their rule).
# Listed, not globbed: a new file is added to its layer here. Used by firmware/CMakeLists.txt
# and by the standalone fuzz project (tests/fuzz/CMakeLists.txt). MHT_FW: the firmware folder.
set(MHT_CORE_SOURCES
    ${MHT_FW}/math/fixed_math.cpp
    ${MHT_FW}/robot/leg_kinematics.cpp)
set(MHT_CONTROL_SOURCES
    ${MHT_FW}/control/command_shaper.cpp
    ${MHT_FW}/control/diff_drive.cpp
    ${MHT_FW}/control/enhanced_follower.cpp
    ${MHT_FW}/control/joint_pid.cpp
    ${MHT_FW}/control/leader_estimator.cpp
    ${MHT_FW}/control/leader_follower.cpp
    ${MHT_FW}/control/posture_law.cpp
    ${MHT_FW}/control/posture_dls.cpp
    ${MHT_FW}/control/proximity_guard.cpp
    ${MHT_FW}/control/wheel_compensation.cpp
    ${MHT_FW}/estimation/attitude_filter.cpp
    ${MHT_FW}/estimation/posture_estimate.cpp)
set(MHT_IO_SOURCES
    ${MHT_FW}/can/can_receiver.cpp
    ${MHT_FW}/can/can_transmitter.cpp
    ${MHT_FW}/can/command_watchdog.cpp
    ${MHT_FW}/can/e2e.cpp
    ${MHT_FW}/can/message_table.cpp
    ${MHT_FW}/can/rx_errors.cpp
    ${MHT_FW}/can/signal_codec.cpp
    ${MHT_FW}/security/boot_epoch.cpp
    ${MHT_FW}/security/command_auth.cpp
    ${MHT_FW}/security/command_mac.cpp
    ${MHT_FW}/security/key_provisioning.cpp
    ${MHT_FW}/security/key_record.cpp
    ${MHT_FW}/security/siphash.cpp
    ${MHT_FW}/security/session_mac.cpp
    ${MHT_FW}/storage/bank_store.cpp
    ${MHT_FW}/storage/crc32.cpp
    ${MHT_FW}/storage/record.cpp
    ${MHT_FW}/storage/record_log.cpp)
set(MHT_PARAMS_SOURCES
    ${MHT_FW}/params/param_codec.cpp
    ${MHT_FW}/params/param_store.cpp
    ${MHT_FW}/params/params.cpp)
set(MHT_APP_SOURCES
    ${MHT_FW}/app/app.cpp
    ${MHT_FW}/app/auth_service.cpp
    ${MHT_FW}/app/boot_report.cpp
    ${MHT_FW}/app/can_io.cpp
    ${MHT_FW}/app/command_auth_boot.cpp
    ${MHT_FW}/app/control_step.cpp
    ${MHT_FW}/app/operator_input.cpp
    ${MHT_FW}/app/param_service.cpp
    ${MHT_FW}/app/sensor_inputs.cpp
    ${MHT_FW}/app/transmit_schedule.cpp
    ${MHT_FW}/app/version.cpp)
set(MHT_FIRMWARE_SOURCES ${MHT_CORE_SOURCES} ${MHT_CONTROL_SOURCES} ${MHT_IO_SOURCES}
    ${MHT_PARAMS_SOURCES} ${MHT_APP_SOURCES})
