# Board support for the cross builds (MHT_TARGET = k64f | qemu_m4): start-up code, linker
# script and HAL per board, and the board's firmware image. Included from the top-level
# CMakeLists.txt only when MHT_TARGET is set (presets k64f and qemu-m4).

set(MHT_TOOLCHAIN_DIR ${PROJECT_SOURCE_DIR}/toolchain)

# HAL and start-up code follow the firmware's warning and language rules.
add_library(mht_board_rules INTERFACE)
target_link_libraries(mht_board_rules INTERFACE mht_strict_warnings mht_embedded_flags)
target_include_directories(mht_board_rules INTERFACE ${PROJECT_SOURCE_DIR})

# mht_target_executable(NAME SOURCES...): an ELF for this board, with a link map, the board's
# linker script, start-up objects and HAL; also NAME.bin and a size report.
function(mht_target_executable name)
    add_executable(${name} ${ARGN})
    # The firmware's app loop calls the HAL and the HAL uses firmware code: one link group.
    target_link_libraries(${name} PRIVATE mht_startup mht_board_rules
                          "$<LINK_GROUP:RESCAN,mht_hal,mht_firmware>")
    target_link_options(${name} PRIVATE -T${MHT_LINKER_SCRIPT}
                        -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
    set_target_properties(${name} PROPERTIES LINK_DEPENDS ${MHT_LINKER_SCRIPT})
    add_custom_command(TARGET ${name} POST_BUILD
        COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}>
                $<TARGET_FILE_DIR:${name}>/${name}.bin
        COMMAND ${CMAKE_SIZE} $<TARGET_FILE:${name}>
        VERBATIM)
endfunction()

if(MHT_TARGET STREQUAL "k64f")
    set(MHT_LINKER_SCRIPT ${MHT_TOOLCHAIN_DIR}/k64f.ld CACHE INTERNAL "")
    add_library(mht_startup OBJECT
        ${MHT_TOOLCHAIN_DIR}/k64f_startup.cpp
        ${MHT_TOOLCHAIN_DIR}/cortex_m4_runtime.cpp
        ${MHT_TOOLCHAIN_DIR}/fault_record.cpp)
    add_library(mht_hal STATIC
        k64f/hal_k64f.cpp
        k64f/boot_reset.cpp
        k64f/clock.cpp
        k64f/flexcan.cpp
        k64f/ftfe_flash.cpp
        k64f/pit_timer.cpp
        k64f/provision_strap.cpp
        k64f/rgb_led.cpp
        k64f/watchdog.cpp)
    target_link_libraries(mht_startup PRIVATE mht_board_rules)
    target_link_libraries(mht_hal PRIVATE mht_board_rules mht_firmware)

    # The firmware image that tools/flash programs.
    mht_target_executable(mht_fw_k64f k64f/k64f_main.cpp)
elseif(MHT_TARGET STREQUAL "qemu_m4")
    set(MHT_LINKER_SCRIPT ${MHT_TOOLCHAIN_DIR}/qemu_m4.ld CACHE INTERNAL "")
    add_library(mht_startup OBJECT
        ${MHT_TOOLCHAIN_DIR}/qemu_m4_startup.cpp
        ${MHT_TOOLCHAIN_DIR}/cortex_m4_runtime.cpp
        ${MHT_TOOLCHAIN_DIR}/fault_record.cpp)
    add_library(mht_hal STATIC
        qemu_m4/hal_qemu.cpp
        qemu_m4/semihosting.cpp)
    target_link_libraries(mht_startup PRIVATE mht_board_rules)
    target_link_libraries(mht_hal PRIVATE mht_board_rules mht_firmware)
    # The QEMU programs are tests: tests/target/CMakeLists.txt.
else()
    message(FATAL_ERROR "MHT_TARGET='${MHT_TARGET}': expected k64f or qemu_m4")
endif()
