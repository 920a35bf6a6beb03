# Tests of the identification layer.
#   test_identify        spec errors (file, line, field), the search space, penalised evaluations,
#                        the checkpoint, determinism over thread counts (small budgets)
#   test_identify_truth  synthetic truth: a perturbed model's `armbench run` series, identified
#                        from the nominal model with `armbench identify` (labels: simulation)
add_executable(test_identify test_identify_spec.cpp test_identify_search.cpp)
target_link_libraries(test_identify PRIVATE armbench_identify GTest::gtest_main armbench_warnings)
target_compile_definitions(test_identify PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_identify WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES TIMEOUT 300
                     DISCOVERY_TIMEOUT 60)

# The CLI on a bad spec: the error names file, line and field, the exit code is 2, nothing is written.
add_test(NAME cli_identify_rejects_a_bad_spec
         COMMAND sh -c "\"$1\" identify \"$2\" --out \"$3\" 2>&1; rc=$?; test $rc -eq 2 && echo EXIT_2; test -e \"$3\" || echo NOTHING_WRITTEN" sh
                 $<TARGET_FILE:armbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_bounds.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_spec_out)
set_tests_properties(cli_identify_rejects_a_bad_spec PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_bounds.yaml:3: field 'parameters\\[0\\]\\.bounds'.*reversed.*EXIT_2.*NOTHING_WRITTEN")
if(ARMBENCH_FAST_TESTS_ONLY)  # the rest: label simulation (tests/CMakeLists.txt)
  return()
endif()

add_executable(test_identify_truth test_identify_truth.cpp)
target_link_libraries(test_identify_truth PRIVATE armbench_identify GTest::gtest_main armbench_warnings)
target_compile_definitions(test_identify_truth PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       ARMBENCH_EXE="$<TARGET_FILE:armbench>")
add_dependencies(test_identify_truth armbench)
gtest_discover_tests(test_identify_truth WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES LABELS "simulation" TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# The identified model (issue 11): loads, holds, stays finite; a small re-identification from the
# committed spec lands within 10 % of the committed objective (labels: simulation).
add_executable(test_identified_model test_identified_model.cpp)
target_link_libraries(test_identified_model PRIVATE armbench_identify armbench_plant GTest::gtest_main armbench_warnings)
target_compile_definitions(test_identified_model PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_identified_model WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES LABELS "simulation" TIMEOUT 900 DISCOVERY_TIMEOUT 60)
