# Tests of the experiment layer.
#   test_experiment      case files, bad input, reference generation, metrics, CSV, atomic
#                        directories, thresholds, paper comparison (no simulator needed)
#   test_experiment_sim  the runner on the simulator: determinism, CLI bad input, gate bites
#   regression           `armbench reproduce` once (fixture), then the CI gate and the claims
add_executable(test_experiment test_case_config.cpp test_overrides.cpp test_outputs.cpp test_output_policy.cpp)
target_link_libraries(test_experiment PRIVATE armbench_case GTest::gtest_main armbench_warnings)
target_compile_definitions(test_experiment PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_experiment WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
if(ARMBENCH_FAST_TESTS_ONLY)  # the rest: labels simulation and regression (tests/CMakeLists.txt)
  return()
endif()

add_executable(test_experiment_sim test_simulation.cpp test_readings.cpp)
target_link_libraries(test_experiment_sim PRIVATE armbench_experiment GTest::gtest_main armbench_warnings)
target_compile_definitions(test_experiment_sim PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       ARMBENCH_EXE="$<TARGET_FILE:armbench>")
add_dependencies(test_experiment_sim armbench)
gtest_discover_tests(test_experiment_sim WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES LABELS "simulation" TIMEOUT 300 DISCOVERY_TIMEOUT 60)

# One reproduction shared by the gate and the claim tests, on the identified model the thresholds
# follow (results/, as ./scripts/reproduce makes it).
set(ARMBENCH_REGRESSION_DIR ${CMAKE_BINARY_DIR}/regression)
add_test(NAME experiment.reproduce
         COMMAND armbench reproduce --out ${ARMBENCH_REGRESSION_DIR} --force
                 --experiments ${PROJECT_SOURCE_DIR}/experiments
                 --actuators ${PROJECT_SOURCE_DIR}/models/rvm1_slide.identified.actuators.yaml --quiet --no-render)
set_tests_properties(experiment.reproduce PROPERTIES FIXTURES_SETUP armbench_reproduction
                     LABELS "regression" TIMEOUT 600)
add_executable(test_experiment_regression test_regression.cpp)
target_link_libraries(test_experiment_regression PRIVATE armbench_case GTest::gtest_main armbench_warnings)
target_compile_definitions(test_experiment_regression PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(t RegressionGate.AllCasesWithinThresholds PaperClaims.ReportedWithTheirNumbers
          PaperClaims.VerdictsMatchTheMetricsFiles)
  add_test(NAME experiment.${t} COMMAND test_experiment_regression --gtest_filter=${t})
  set_tests_properties(experiment.${t} PROPERTIES FIXTURES_REQUIRED armbench_reproduction LABELS "regression"
                       ENVIRONMENT "ARMBENCH_REGRESSION_DIR=${ARMBENCH_REGRESSION_DIR}")
endforeach()

# kill -9 at random points of `reproduce`, SIGTERM/SIGINT during run and reproduce (20 trials).
add_test(NAME experiment.kill_reproduce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_reproduce_test.sh $<TARGET_FILE:armbench> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch_kill_reproduce 20)
set_tests_properties(experiment.kill_reproduce PROPERTIES LABELS "simulation" TIMEOUT 900)
# A full disk: run, reproduce and render into a 3 MiB tmpfs (private mount namespace; skipped
# where mounting is not permitted): a documented status, the path named, nothing left, the
# previous result intact.
add_test(NAME experiment.full_disk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.sh $<TARGET_FILE:armbench> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/scratch_full_disk)
set_tests_properties(experiment.full_disk PROPERTIES LABELS "simulation" TIMEOUT 600 SKIP_RETURN_CODE 77)
# A fresh reproduction's files match the data dictionary (results/DATA.md), whatever is committed.
add_test(NAME experiment.fresh_results_match_the_data_dictionary
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/results/check_results_data.py
                 ${ARMBENCH_REGRESSION_DIR} ${PROJECT_SOURCE_DIR}/results/DATA.md)
set_tests_properties(experiment.fresh_results_match_the_data_dictionary PROPERTIES
  FIXTURES_REQUIRED armbench_reproduction LABELS "regression;results")
# The manifest records the exact argv (options such as --controllers, --cycles, --seed, --no-render
# included), git describe --dirty, build, machine, the resolved configuration and the version.
set(_prov_out ${CMAKE_CURRENT_BINARY_DIR}/provenance_run)
add_test(NAME experiment.manifest_records_exact_argv_and_provenance
         COMMAND sh -c "rm -rf \"$2\" && \"$1\" run \"$3\" --out \"$2\" --controllers pid,sofc --cycles 1 --seed 7 --no-render --quiet && /usr/bin/python3 \"$4\" \"$1\" \"$2\" \"$1\" run \"$3\" --out \"$2\" --controllers pid,sofc --cycles 1 --seed 7 --no-render --quiet"
                 sh $<TARGET_FILE:armbench> ${_prov_out} ${PROJECT_SOURCE_DIR}/experiments/case1.yaml
                 ${PROJECT_SOURCE_DIR}/tests/results/check_manifest.py)
set_tests_properties(experiment.manifest_records_exact_argv_and_provenance PROPERTIES
  LABELS "simulation;results" TIMEOUT 300 PASS_REGULAR_EXPRESSION "12 checks, 0 findings")
