cmake_minimum_required(VERSION 3.25)
project(mht LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Host builds carry the simulator, tools, tests and benchmarks; cross builds only the firmware.
option(MHT_HOST "Build host programs, tests and benchmarks" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The firmware's warning contract: every warning is an error, including implicit narrowing.
add_library(mht_strict_warnings INTERFACE)
target_compile_options(mht_strict_warnings INTERFACE
    -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Werror)

# Code that runs on the MCU: no exceptions, no RTTI.
add_library(mht_embedded_flags INTERFACE)
target_compile_options(mht_embedded_flags INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
# Cross builds also write GCC's per-function stack figures and call graph (.su, .ci next to
# each object; code generation is unchanged): tests/stack_usage.py bounds the tick's stack
# from them (ctest k64f_stack_budget).
if(MHT_TARGET)
    target_compile_options(mht_embedded_flags INTERFACE -fstack-usage -fcallgraph-info=su)
    # The contact posture law does not fit the K64F's flash (firmware/control/posture_law_choice.hpp).
    target_compile_definitions(mht_embedded_flags INTERFACE MHT_CONTACT_POSTURE_LAW=0)
endif()

add_subdirectory(firmware)

if(MHT_HOST)
    enable_testing()
    add_subdirectory(host_sim)
    add_subdirectory(tests)
endif()

# Cross builds (presets k64f, qemu-m4; toolchain/arm-none-eabi.cmake): only the firmware
# library, the board support and the board's own executables and tests.
set(MHT_TARGET "" CACHE STRING "Board of a cross build: k64f or qemu_m4 (empty: host build)")
if(MHT_TARGET)
    enable_testing()
    add_subdirectory(hal)
    add_subdirectory(tests/target)
endif()
