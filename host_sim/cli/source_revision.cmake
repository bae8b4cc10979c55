# Writes OUT (a C++ file defining mht::cli::source_revision()) from `git describe` of
# SOURCE_DIR; run at every build, it rewrites OUT only when the revision changed.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE MHT_SOURCE_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR MHT_SOURCE_REVISION STREQUAL "")
    set(MHT_SOURCE_REVISION "unknown (not built from a git checkout)")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/source_revision.cpp.in" "${OUT}" @ONLY)
