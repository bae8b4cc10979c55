# Tests of the cross builds. Included from the top-level CMakeLists.txt when MHT_TARGET is set.
#   k64f:    the firmware image's flash configuration field, vector table, and link check
#   qemu_m4: programs run on QEMU mps2-an386 (PIL): semihosting exit status, HAL timing,
#            bit-exact math core against the host build, the control-step replay, the App's
#            CAN path replay
set(here ${CMAKE_CURRENT_SOURCE_DIR})

if(MHT_TARGET STREQUAL "k64f")
    set(fw $<TARGET_FILE:mht_fw_k64f>)
    add_test(NAME k64f_flash_config_unsecured COMMAND ${here}/check_flash_config.sh ${fw})
    add_test(NAME k64f_flash_config_check_rejects_bad_fields
             COMMAND ${here}/check_flash_config_rejects.sh ${fw})
    # SRAM 0x1FFF0000..0x20030000, flash 0..1 MiB.
    add_test(NAME k64f_vector_table
             COMMAND ${here}/check_vector_table.sh ${fw} 0x1FFF0000 0x20030000 0x100000)
    # A stack overflow faults: the stack starts at the bottom of SRAM_L (issue 18 item 13).
    add_test(NAME k64f_stack_overflow_faults
             COMMAND ${here}/check_stack_guard.sh ${fw} 0x1FFF0000)
    # The whole image, libc and libgcc included: no allocation, exceptions or unwinder.
    add_test(NAME k64f_links_no_allocation
             COMMAND ${PROJECT_SOURCE_DIR}/tests/check_no_allocation.sh ${fw})
    # No floating point at run time in the Q16 image; the probe (float and double on
    # purpose) must be rejected with status 1, so the check is known to bite.
    add_test(NAME k64f_image_has_no_floating_point
             COMMAND ${here}/check_no_floating_point.sh ${fw})
    mht_target_executable(fp_probe fp_probe.cpp)
    add_test(NAME k64f_floating_point_check_rejects_probe
             COMMAND sh -c "${here}/check_no_floating_point.sh $<TARGET_FILE:fp_probe>; test $? -eq 1")
    # Issue 17's budgets: flash (text + data) <= 64 KiB, static RAM (data + bss + the reserved
    # stack) <= 16 KiB, and the control step's worst-case stack <= 2 KiB from GCC's own
    # per-function figures (-fstack-usage -fcallgraph-info, CMakeLists.txt). The whole tick
    # is not a static bound (the flash device is called through function pointers); its
    # painted high-water mark is in tools/pil-bench.
    add_test(NAME k64f_image_budget COMMAND ${here}/check_image_budget.sh ${fw} 65536 16384)
    add_test(NAME k64f_stack_budget
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/stack_usage.py ${CMAKE_BINARY_DIR}
                     ControlStepINS_3Q16ENS_12NoStageProbeEE3run --budget 2048)
    set_tests_properties(k64f_image_budget k64f_stack_budget PROPERTIES LABELS target)
    set_tests_properties(k64f_flash_config_unsecured k64f_flash_config_check_rejects_bad_fields
                         k64f_vector_table k64f_stack_overflow_faults k64f_links_no_allocation
                         k64f_image_has_no_floating_point k64f_floating_point_check_rejects_probe
                         PROPERTIES LABELS target)
    return()
endif()

# ---- qemu_m4 ----
find_program(MHT_QEMU qemu-system-arm REQUIRED)

# mht_qemu_program(NAME SOURCE): a QEMU ELF in bin/.
function(mht_qemu_program name)
    mht_target_executable(${name} ${ARGN})
endfunction()

# The host twins, compiled natively from the same sources (see host_reference/).
include(ExternalProject)
set(host_ref_dir ${CMAKE_BINARY_DIR}/host_reference)
ExternalProject_Add(mht_host_reference
    SOURCE_DIR ${here}/host_reference
    BINARY_DIR ${host_ref_dir}
    CMAKE_ARGS -DMHT_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
               -DCMAKE_RUNTIME_OUTPUT_DIRECTORY=${host_ref_dir}/bin
               -DCMAKE_ARCHIVE_OUTPUT_DIRECTORY=${host_ref_dir}/lib
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD OFF)

# A failing program must fail its test: main's return value reaches QEMU's exit status.
mht_qemu_program(qemu_exit_status qemu_exit_status.cpp)
add_test(NAME qemu_semihosting_exit_status
         COMMAND ${here}/run_qemu.sh --timeout 30 --expect-status 3
                 $<TARGET_FILE:qemu_exit_status> 3)

# SysTick period and now_us under deterministic virtual time.
mht_qemu_program(qemu_hal_timing qemu_hal_timing.cpp)
add_test(NAME qemu_hal_timing
         COMMAND ${here}/run_qemu.sh --icount --timeout 60 $<TARGET_FILE:qemu_hal_timing>)

# A forced HardFault is recorded in no-init RAM, the machine resets, and the next boot
# reports kind and PC (issue 18 item 14).
mht_qemu_program(qemu_fault_record qemu_fault_record.cpp)
add_test(NAME qemu_fault_recorded_across_reset
         COMMAND ${here}/run_qemu.sh --timeout 30 $<TARGET_FILE:qemu_fault_record>)

# The App on the QEMU HAL with a silent bus: IDLE, zero voltages, one step per tick.
mht_qemu_program(qemu_app_loop qemu_app_loop.cpp)
add_test(NAME qemu_app_loop_idles_without_inputs
         COMMAND ${here}/run_qemu.sh --icount --timeout 60 $<TARGET_FILE:qemu_app_loop>)

# Math core bit-exact on the Cortex-M4.
mht_qemu_program(pil_math pil_math_qemu.cpp)
add_test(NAME pil_math_bit_exact
         COMMAND ${here}/compare_pil_output.sh 14 ${host_ref_dir}/bin/pil_math_host
                 $<TARGET_FILE:pil_math>)

# The whole control step bit-exact on the Cortex-M4, over a recorded closed-loop
# quarter_circle run (>= 5000 ticks).
mht_qemu_program(pil_step pil_step_qemu.cpp)
add_test(NAME pil_step_bit_exact
         COMMAND ${here}/compare_step_replay.sh ${host_ref_dir}/bin/pil_record_host
                 ${host_ref_dir}/bin/pil_step_host $<TARGET_FILE:pil_step>
                 ${PROJECT_SOURCE_DIR}/host_sim/scenarios/quarter_circle.json
                 ${CMAKE_BINARY_DIR}/pil/quarter_circle 5000)
# The same with the enhanced follower (the controller choice is one of the input words) and
# over a fault run (the leader occluded for 2 s).
add_test(NAME pil_step_enhanced_bit_exact
         COMMAND ${here}/compare_step_replay.sh ${host_ref_dir}/bin/pil_record_host
                 ${host_ref_dir}/bin/pil_step_host $<TARGET_FILE:pil_step>
                 ${PROJECT_SOURCE_DIR}/host_sim/scenarios/quarter_circle.json
                 ${CMAKE_BINARY_DIR}/pil/quarter_circle_enhanced 5000 --controller enhanced)
add_test(NAME pil_step_fault_run_bit_exact
         COMMAND ${here}/compare_step_replay.sh ${host_ref_dir}/bin/pil_record_host
                 ${host_ref_dir}/bin/pil_step_host $<TARGET_FILE:pil_step>
                 ${PROJECT_SOURCE_DIR}/host_sim/scenarios/quarter_circle.json
                 ${CMAKE_BINARY_DIR}/pil/quarter_circle_occlusion 1400 --duration 9 --fault occlusion@5+2)

# The App itself on the Cortex-M4, CAN path included: the frames a closed-loop host run's App
# received are replayed into the QEMU build through the board's CAN port; every frame it sends
# must equal the host's (>= 5000 ticks).
mht_qemu_program(pil_app pil_app_qemu.cpp)
add_test(NAME pil_app_can_bit_exact
         COMMAND ${here}/compare_can_replay.sh ${host_ref_dir}/bin/pil_record_host
                 $<TARGET_FILE:pil_app> ${PROJECT_SOURCE_DIR}/host_sim/scenarios/quarter_circle.json
                 ${CMAKE_BINARY_DIR}/pil/quarter_circle_can 5000)

set_tests_properties(qemu_semihosting_exit_status qemu_hal_timing qemu_fault_recorded_across_reset
                     qemu_app_loop_idles_without_inputs pil_math_bit_exact
                     pil_step_bit_exact pil_step_enhanced_bit_exact pil_step_fault_run_bit_exact
                     pil_app_can_bit_exact PROPERTIES LABELS "target;pil")

# The benchmark program of tools/pil-bench. Its figures are reported, not judged; the test
# only keeps the program producing all of them.
mht_qemu_program(pil_bench pil_bench_qemu.cpp)
add_test(NAME pil_bench_reports_every_figure
         COMMAND ${here}/check_pil_bench.sh ${host_ref_dir}/bin/pil_record_host
                 $<TARGET_FILE:pil_bench> ${PROJECT_SOURCE_DIR}/host_sim/scenarios/quarter_circle.json
                 ${CMAKE_BINARY_DIR}/pil/bench_check)
set_tests_properties(pil_bench_reports_every_figure PROPERTIES LABELS "target;pil")
