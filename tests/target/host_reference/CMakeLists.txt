# Native (host) twins of the PIL programs, built by the qemu-m4 build as an ExternalProject
# with the host compiler. They compile the same firmware sources with the same
# firmware/CMakeLists.txt, so a PIL comparison is "same source, two compilers, two ISAs".
cmake_minimum_required(VERSION 3.25)
project(mht_host_reference LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(MHT_SOURCE_DIR "" CACHE PATH "the project's source directory")
if(NOT MHT_SOURCE_DIR)
    message(FATAL_ERROR "MHT_SOURCE_DIR not set")
endif()

# The same interface targets the top-level CMakeLists.txt gives firmware/CMakeLists.txt.
add_library(mht_strict_warnings INTERFACE)
target_compile_options(mht_strict_warnings INTERFACE
    -Wall -Wextra -Wconversion -Wsign-conversion -Wshadow -Werror)
add_library(mht_embedded_flags INTERFACE)
target_compile_options(mht_embedded_flags INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti>)
set(PROJECT_SOURCE_DIR ${MHT_SOURCE_DIR})
add_subdirectory(${MHT_SOURCE_DIR}/firmware firmware)

# Replay twins: the firmware only.
foreach(name pil_math_host pil_step_host)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE mht_firmware mht_strict_warnings)
    target_include_directories(${name} PRIVATE ${MHT_SOURCE_DIR})
endforeach()

# The recorder: the in-process simulator's sources (everything in host_sim/{plant,scenario,
# sim,faults} but its HAL, which recording_hal.cpp replaces; the in-memory CAN bus and the
# plant's CAN nodes) and the firmware's App.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB sim_sources CONFIGURE_DEPENDS
     ${MHT_SOURCE_DIR}/host_sim/plant/*.cpp
     ${MHT_SOURCE_DIR}/host_sim/scenario/*.cpp
     ${MHT_SOURCE_DIR}/host_sim/sim/*.cpp
     ${MHT_SOURCE_DIR}/host_sim/faults/*.cpp)
list(FILTER sim_sources EXCLUDE REGEX "/sim_hal\\.cpp$")
foreach(f in_process_bus plant_node command_key command_signer)
    list(APPEND sim_sources ${MHT_SOURCE_DIR}/host_sim/can/${f}.cpp)
endforeach()
# The built-in plant calibrations compiled in, as host_sim/CMakeLists.txt does.
file(GLOB calibration_files CONFIGURE_DEPENDS ${MHT_SOURCE_DIR}/host_sim/plant/calibrations/*.json)
set(MHT_BUILTIN_CALIBRATIONS "")
foreach(file ${calibration_files})
    get_filename_component(name ${file} NAME_WE)
    file(READ ${file} text)
    string(APPEND MHT_BUILTIN_CALIBRATIONS "    {\"${name}\", R\"mhtjson(${text})mhtjson\"},\n")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(${MHT_SOURCE_DIR}/host_sim/plant/builtin_calibrations.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/builtin_calibrations.cpp @ONLY)
list(APPEND sim_sources ${CMAKE_CURRENT_BINARY_DIR}/builtin_calibrations.cpp)
add_executable(pil_record_host pil_record_host.cpp recording_hal.cpp ${sim_sources})
target_link_libraries(pil_record_host PRIVATE mht_firmware Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
target_include_directories(pil_record_host PRIVATE ${MHT_SOURCE_DIR})
target_compile_options(pil_record_host PRIVATE -Wall -Wextra)
