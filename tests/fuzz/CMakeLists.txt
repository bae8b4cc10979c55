# Fuzz targets (README in run-fuzz): one LLVMFuzzerTestOneInput per *_fuzz.cpp.
#
# Two ways in:
#   - from tests/CMakeLists.txt (the ordinary g++ host build): each target is linked to
#     regression_main.cpp and mht_firmware, and CTest replays tests/fuzz/regressions/<target>/
#     (inputs that once failed) and the seed corpus tests/fuzz/corpus/<target>/;
#   - as its own top-level project with clang (tests/fuzz/run-fuzz does this): the firmware
#     sources and each target are built with -fsanitize=fuzzer,address,undefined.
cmake_minimum_required(VERSION 3.25)

file(GLOB MHT_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*_fuzz.cpp)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    project(mht_fuzz LANGUAGES CXX)
    set(CMAKE_CXX_STANDARD 17)
    set(CMAKE_CXX_STANDARD_REQUIRED ON)
    set(CMAKE_CXX_EXTENSIONS OFF)
    get_filename_component(MHT_REPO ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
    set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

    # Every UB report is fatal, so libFuzzer stops at it and saves the input.
    set(MHT_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer)
    set(MHT_FW ${MHT_REPO}/firmware)
    include(${MHT_FW}/sources.cmake)
    add_library(mht_firmware_fuzz STATIC ${MHT_FIRMWARE_SOURCES})
    target_include_directories(mht_firmware_fuzz PUBLIC ${MHT_REPO})
    target_compile_options(mht_firmware_fuzz PUBLIC ${MHT_FUZZ_SANITIZE} -g -O1
                           PRIVATE -fsanitize=fuzzer-no-link -fno-exceptions)
    target_link_options(mht_firmware_fuzz PUBLIC ${MHT_FUZZ_SANITIZE})

    foreach(src ${MHT_FUZZ_TARGET_SOURCES})
        get_filename_component(name ${src} NAME_WE)
        add_executable(${name} ${src})
        target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_libraries(${name} PRIVATE mht_firmware_fuzz)
    endforeach()
    return()
endif()

foreach(src ${MHT_FUZZ_TARGET_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" target ${name})
    add_executable(fuzz_regression_${target} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/regression_main.cpp)
    target_link_libraries(fuzz_regression_${target} PRIVATE mht_firmware mht_test_support)
    add_test(NAME fuzz_regression_${target}
             COMMAND fuzz_regression_${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_regression_${target} PROPERTIES LABELS unit)
endforeach()
