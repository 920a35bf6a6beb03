# The MATLAB / fuzzylite exports (src/export): fuzzylite reads the .fis and .fll back and must
# evaluate them to the core's fuzzy law; matio reads results.mat back.
pkg_check_modules(ARMBENCH_TEST_FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(ARMBENCH_TEST_MATIO REQUIRED IMPORTED_TARGET matio)
add_executable(test_export test_export.cpp)
target_link_libraries(test_export PRIVATE armbench_export PkgConfig::ARMBENCH_TEST_FUZZYLITE PkgConfig::ARMBENCH_TEST_MATIO
                      GTest::gtest_main armbench_warnings)
target_compile_definitions(test_export PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_export WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
