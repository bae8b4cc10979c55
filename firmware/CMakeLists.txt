# The firmware as layered libraries (tools/check-layering): each links only the layers below
# it, so a call upward does not link, and the mht_layering check runs before any of them
# compiles, so an include upward fails the build.
#   mht_core <- mht_control <- mht_io <- mht_params <- mht_firmware (the app)
set(MHT_FW ${CMAKE_CURRENT_SOURCE_DIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_target(mht_layering
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-layering --root ${PROJECT_SOURCE_DIR}
    COMMENT "Checking that firmware includes point down the layers"
    VERBATIM)

function(mht_firmware_layer name)
    cmake_parse_arguments(L "" "" "SOURCES;BELOW" ${ARGN})
    add_library(${name} STATIC ${L_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${L_BELOW} PRIVATE mht_strict_warnings mht_embedded_flags)
    add_dependencies(${name} mht_layering)
endfunction()

mht_firmware_layer(mht_core SOURCES ${MHT_CORE_SOURCES})
mht_firmware_layer(mht_control SOURCES ${MHT_CONTROL_SOURCES} BELOW mht_core)
mht_firmware_layer(mht_io SOURCES ${MHT_IO_SOURCES} BELOW mht_core)
mht_firmware_layer(mht_params SOURCES ${MHT_PARAMS_SOURCES} BELOW mht_control mht_io)
mht_firmware_layer(mht_firmware SOURCES ${MHT_APP_SOURCES} BELOW mht_params)
