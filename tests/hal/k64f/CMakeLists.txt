# Tests of hal/k64f/ on the host (the FTFE driver against a model of the controller; the
# FlexCAN and PIT drivers compiled for the register model, register_model.hpp).
mht_add_tests(LABEL unit)
target_sources(flexcan_pit_model_test PRIVATE ${PROJECT_SOURCE_DIR}/hal/k64f/flexcan.cpp
                                              ${PROJECT_SOURCE_DIR}/hal/k64f/pit_timer.cpp)
target_compile_definitions(flexcan_pit_model_test PRIVATE MHT_K64F_REGISTER_MODEL)
