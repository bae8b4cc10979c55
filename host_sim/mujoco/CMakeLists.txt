# The MuJoCo plant ("--plant mujoco"): MJCF generator, MujocoPlant, error handling, its tests
# (tests/host_sim/mujoco/) and the real-time-factor benchmark. Debian's libmujoco-dev 2.2.2; its CMake
# config also needs libqhull-dev (an include path it exports) and OpenGL (find_dependency).
find_package(mujoco 2.2 QUIET)
if(NOT mujoco_FOUND)
    message(WARNING "MuJoCo not found (apt-get install libmujoco-dev libqhull-dev libgl-dev "
                    "libopengl-dev): --plant mujoco is disabled")
    return()
endif()

add_library(mht_mujoco STATIC
    mujoco_errors.cpp
    mujoco_model.cpp
    hydraulic_joint.cpp
    mujoco_calibration.cpp
    mujoco_drive_fit.cpp
    tyre_contact.cpp
    mjcf_model.cpp
    mujoco_plant.cpp
    mujoco_ground_truth.cpp)
target_include_directories(mht_mujoco PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mht_mujoco PUBLIC mht_sim_core mujoco::mujoco PRIVATE mht_host_warnings)

# The benchmark: real-time factor of the plant alone and of mht_sim closed loop.
add_executable(mht_mujoco_rtf mujoco_rtf_bench.cpp)
target_link_libraries(mht_mujoco_rtf PRIVATE mht_mujoco mht_host_warnings)

# Tests.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB mujoco_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/host_sim/mujoco/*_test.cpp)
foreach(src ${mujoco_tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE mht_mujoco GTest::gtest_main mht_host_warnings)
    # The closed-loop tests run the real mht_sim (tests/host_sim/app/scenario_support.hpp).
    target_compile_definitions(${name} PRIVATE MHT_SCENARIO_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
                                               MHT_SIM_PATH="$<TARGET_FILE:mht_sim>")
    add_dependencies(${name} mht_sim)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mujoco TIMEOUT 300)
endforeach()

# mht_sim --plant mujoco (the program is defined in host_sim/CMakeLists.txt).
target_link_libraries(mht_sim PRIVATE mht_mujoco)
target_compile_definitions(mht_sim PRIVATE MHT_WITH_MUJOCO)
