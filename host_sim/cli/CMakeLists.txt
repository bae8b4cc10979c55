# The host programs' shared front door (options, exit codes, --version, progress).
set(revision_cpp ${CMAKE_CURRENT_BINARY_DIR}/source_revision.cpp)
add_custom_target(mht_source_revision
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${revision_cpp}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/source_revision.cmake
    BYPRODUCTS ${revision_cpp}
    COMMENT "source revision for --version")
add_library(mht_cli STATIC front_door.cpp progress.cpp stop_signals.cpp ${revision_cpp})
add_dependencies(mht_cli mht_source_revision)
target_include_directories(mht_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mht_cli PUBLIC CLI11::CLI11 PRIVATE mht_host_warnings)
