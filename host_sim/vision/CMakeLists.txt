# Vision leader tracker (issue 10): the tracker library, the synthetic camera, calibration
# fitting, the CLIs mht_tracker and mht_synth_camera, a benchmark, and the tests in tests/host_sim/vision.
#
# Debian's minimal OpenCV 4.6 module packages (libopencv-{core,imgproc,video,imgcodecs,
# videoio}-dev) ship no CMake config or pkg-config file (those come with the large
# libopencv-dev), so the modules are found one by one when OpenCVConfig.cmake is absent.
# The repository root (this folder is host_sim/vision).
get_filename_component(MHT_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(OpenCV 4 QUIET COMPONENTS core imgproc video imgcodecs videoio)
if(OpenCV_FOUND)
    set(MHT_OPENCV_LIBS ${OpenCV_LIBS})
    set(MHT_OPENCV_INCLUDE ${OpenCV_INCLUDE_DIRS})
else()
    find_path(MHT_OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4)
    set(MHT_OPENCV_LIBS "")
    foreach(module core imgproc video imgcodecs videoio)
        find_library(MHT_OPENCV_${module} opencv_${module})
        if(NOT MHT_OPENCV_${module})
            message(FATAL_ERROR "OpenCV module ${module} not found: run tools/setup")
        endif()
        list(APPEND MHT_OPENCV_LIBS ${MHT_OPENCV_${module}})
    endforeach()
    if(NOT MHT_OPENCV_INCLUDE)
        message(FATAL_ERROR "OpenCV headers not found: run tools/setup")
    endif()
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_library(mht_opencv INTERFACE)
target_include_directories(mht_opencv SYSTEM INTERFACE ${MHT_OPENCV_INCLUDE})
target_link_libraries(mht_opencv INTERFACE ${MHT_OPENCV_LIBS})

# Host code, but held to most of the firmware's warnings (not -Werror: OpenCV evolves).
add_library(mht_vision_warnings INTERFACE)
target_compile_options(mht_vision_warnings INTERFACE -Wall -Wextra -Wshadow)

add_library(mht_vision STATIC
    csv_table.cpp
    intrinsics.cpp
    range_calibration.cpp
    calibration_fit.cpp
    ball_colour.cpp
    ball_edge_fit.cpp
    ball_tracker.cpp
    leader_geometry.cpp
    leader_pipeline.cpp
    pan_tilt.cpp
    pan_tilt_search.cpp
    frame_source.cpp
    measurement_sink.cpp
    can_measurement_sink.cpp
    synthetic_camera.cpp
    leader_script.cpp
    vision_sensor.cpp
    vision_leader_camera.cpp
    track_command.cpp
    calibrate_command.cpp
    tracker_cli.cpp
    synth_camera_cli.cpp)
target_include_directories(mht_vision PUBLIC ${MHT_ROOT})
target_link_libraries(mht_vision
    PUBLIC mht_opencv nlohmann_json::nlohmann_json mht_firmware mht_can_host
    PRIVATE mht_cli mht_vision_warnings)

add_executable(mht_tracker mht_tracker_main.cpp)
target_link_libraries(mht_tracker PRIVATE mht_vision mht_vision_warnings)

add_executable(mht_synth_camera mht_synth_camera_main.cpp)
target_link_libraries(mht_synth_camera PRIVATE mht_vision mht_vision_warnings)

# --sensor vision for mht_sim and mht_plant (host_sim/app/run_options.hpp declares it for
# both): the vision pipeline behind SimSession's leader-sensor seam. mht_plant is defined
# after this folder (host_sim/can), so its link waits until the whole tree has been read.
add_library(mht_vision_sim STATIC vision_leader_sensor.cpp)
target_link_libraries(mht_vision_sim PUBLIC mht_vision mht_sim_core PRIVATE mht_vision_warnings)
target_link_libraries(mht_sim PRIVATE mht_vision_sim)
function(mht_link_vision_sim)
    if(TARGET mht_plant)
        target_link_libraries(mht_plant PRIVATE mht_vision_sim)
    endif()
endfunction()
cmake_language(DEFER DIRECTORY ${MHT_ROOT} CALL mht_link_vision_sim)

# Benchmark: prints frames per second at 640x480 on one core; never passes or fails.
find_package(benchmark REQUIRED)
add_executable(mht_tracker_bench tracker_bench.cpp)
target_link_libraries(mht_tracker_bench PRIVATE mht_vision benchmark::benchmark mht_vision_warnings)

# Tests live in tests/host_sim/vision (one gtest executable per *_test.cpp, like tests/firmware/<folder>).
find_package(GTest REQUIRED)
include(GoogleTest)
add_library(mht_vision_test_support STATIC ${MHT_ROOT}/tests/host_sim/vision/vision_test_support.cpp)
target_link_libraries(mht_vision_test_support PUBLIC mht_vision PRIVATE mht_vision_warnings)
file(GLOB MHT_VISION_TESTS CONFIGURE_DEPENDS ${MHT_ROOT}/tests/host_sim/vision/*_test.cpp)
foreach(src ${MHT_VISION_TESTS})
    get_filename_component(stem ${src} NAME_WE)
    # vision_<stem>: no clash with the tests/firmware and tests/host_sim targets.
    if(stem MATCHES "^vision_")
        set(name ${stem})
    else()
        set(name vision_${stem})
    endif()
    add_executable(${name} ${src})
    # The support library's one-thread OpenCV setting lives in a static initialiser: keep it.
    target_link_libraries(${name} PRIVATE -Wl,--whole-archive mht_vision_test_support -Wl,--no-whole-archive
                                          mht_vision GTest::gtest_main mht_vision_warnings)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vision)
endforeach()

# The real programs end to end: synthetic sequence -> mht_tracker -> CSV, and exit status 2
# with a message for malformed input.
add_test(NAME vision_cli_end_to_end
         COMMAND bash ${MHT_ROOT}/tests/host_sim/vision/cli_end_to_end.sh
                 $<TARGET_FILE:mht_synth_camera> $<TARGET_FILE:mht_tracker>)
set_tests_properties(vision_cli_end_to_end PROPERTIES LABELS vision TIMEOUT 120)

# mht_tracker --can on a real SocketCAN interface, inside the vcan VM (tools/vcan-vm). Like
# the other VM tests, only in the plain build (sanitizer binaries would need their runtime in
# the guest).
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    add_test(NAME vision_can_vm
             COMMAND bash ${MHT_ROOT}/tests/host_sim/vision/vision_can_vm.sh
                     $<TARGET_FILE:mht_synth_camera> $<TARGET_FILE:mht_tracker>)
    set_tests_properties(vision_can_vm PROPERTIES LABELS "vision;vm" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
