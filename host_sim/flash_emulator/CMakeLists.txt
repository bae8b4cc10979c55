# File-backed K64F flash emulator (host side of firmware/storage/flash.hpp) and the tests that
# need it or libsodium.
add_library(mht_flash_emulator STATIC flash_emulator.cpp)
target_include_directories(mht_flash_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mht_flash_emulator PUBLIC mht_firmware PRIVATE mht_host_warnings)

# libsodium (Debian libsodium-dev, installed by tools/setup): crypto_shorthash is the
# independent SipHash-2-4 the firmware's is checked against.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)

# tests/firmware/<folder>/*_test.cpp are registered by their folders and link only the firmware; the
# targets exist once the whole tree has been read, so link the extras then.
function(mht_link_storage_security_tests)
    foreach(name param_store_test param_store_power_cut_test param_record_migration_test
                 param_store_wear_test boot_flash_wear_test
                 command_auth_test boot_epoch_test
                 can_io_auth_test can_io_param_save_test boot_report_test)
        if(TARGET ${name})
            target_link_libraries(${name} PRIVATE mht_flash_emulator)
        endif()
    endforeach()
    foreach(name siphash_test command_auth_test)
        if(TARGET ${name})
            target_link_libraries(${name} PRIVATE PkgConfig::SODIUM)
        endif()
    endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL mht_link_storage_security_tests)
