# Tests of hal/k64f/ on the host (the FTFE driver against a model of the controller; the
# FlexCAN, PIT and strap drivers and the reset-reason logic compiled for the register model, register_model.hpp).
mht_add_tests(LABEL unit)
target_sources(board_drivers_model_test PRIVATE ${PROJECT_SOURCE_DIR}/hal/k64f/flexcan.cpp
                                                ${PROJECT_SOURCE_DIR}/hal/k64f/pit_timer.cpp
                                                ${PROJECT_SOURCE_DIR}/hal/k64f/provision_strap.cpp
                                                ${PROJECT_SOURCE_DIR}/hal/k64f/boot_reset.cpp)
target_compile_definitions(board_drivers_model_test PRIVATE MHT_K64F_REGISTER_MODEL)
