# Tests of the identification layer.
#   test_identify        spec errors (file, line, field), the search space, penalised evaluations,
#                        the checkpoint, determinism over thread counts (small budgets)
#   test_identify_truth  synthetic truth: a perturbed model's `armbench run` series, identified
#                        from the nominal model with `armbench identify` (labels: simulation)
if(NOT TARGET armbench_identify OR NOT TARGET armbench)
  return()
endif()
add_executable(test_identify test_identify_spec.cpp test_identify_search.cpp)
target_link_libraries(test_identify PRIVATE armbench_identify GTest::gtest_main armbench_warnings)
target_compile_definitions(test_identify PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_identify WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES TIMEOUT 300
                     DISCOVERY_TIMEOUT 60)

add_executable(test_identify_truth test_identify_truth.cpp)
target_link_libraries(test_identify_truth PRIVATE armbench_identify GTest::gtest_main armbench_warnings)
target_compile_definitions(test_identify_truth PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       ARMBENCH_EXE="$<TARGET_FILE:armbench>")
add_dependencies(test_identify_truth armbench)
gtest_discover_tests(test_identify_truth WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES LABELS "simulation" TIMEOUT 600 DISCOVERY_TIMEOUT 60)
