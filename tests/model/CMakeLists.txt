# Tests of the robot description: URDF loading and validation, URDF frames vs the D-H model,
# actuator YAML validation.
add_executable(test_model test_robot_model.cpp test_actuator_model.cpp)
target_link_libraries(test_model PRIVATE armbench_model GTest::gtest_main armbench_warnings)
target_compile_definitions(test_model PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_model)

if(TARGET armbench_kinematics)
  add_executable(test_model_vs_dh test_urdf_matches_dh.cpp)
  target_link_libraries(test_model_vs_dh PRIVATE armbench_model armbench_kinematics GTest::gtest_main armbench_warnings)
  target_compile_definitions(test_model_vs_dh PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_model_vs_dh)
endif()
