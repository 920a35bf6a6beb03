# Tests of the controller core. test_control: behaviour; test_control_alloc: its own executable
# because it replaces the global operator new/delete to count allocations during update().
add_executable(test_control
  test_fuzzy_rule_table.cpp
  test_sofc_update.cpp
  test_rbf_network.cpp
  test_lm_step.cpp
  test_coupling_network.cpp
  test_controller_safety.cpp
  test_learned_state.cpp
  test_pid_law.cpp
  test_factory.cpp
  test_controller_schema.cpp
  test_compensators.cpp
  test_sofc_pid.cpp
  test_hfnc_error_change.cpp
  test_servo_learning.cpp
  test_readings_keys.cpp
)
target_link_libraries(test_control PRIVATE armbench_control GTest::gtest GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_control)

add_executable(test_control_alloc test_no_allocation.cpp)
target_link_libraries(test_control_alloc PRIVATE armbench_control GTest::gtest GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_control_alloc)

# Diagnostic executable (not a test): the controllers on the Bullet plant.
if(ARMBENCH_FAST_TESTS_ONLY)
  return()
endif()
add_executable(control_plant_probe control_plant_probe.cpp)
target_link_libraries(control_plant_probe PRIVATE armbench_control armbench_plant armbench_warnings)
target_compile_definitions(control_plant_probe PRIVATE ARMBENCH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
