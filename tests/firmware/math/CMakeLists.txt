# Tests of firmware/math/ (one executable per *_test.cpp, tests/CMakeLists.txt mht_add_tests).
mht_add_tests(LABEL unit)
