# Tests of the robot description: URDF loading and validation, URDF frames vs the D-H model,
# actuator YAML validation.
add_executable(test_model test_robot_model.cpp test_actuator_model.cpp test_actuator_schema.cpp)
target_link_libraries(test_model PRIVATE armbench_model GTest::gtest_main armbench_warnings)
target_compile_definitions(test_model PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_model)

add_executable(test_model_vs_dh test_urdf_matches_dh.cpp)
target_link_libraries(test_model_vs_dh PRIVATE armbench_model armbench_kinematics GTest::gtest_main armbench_warnings)
target_compile_definitions(test_model_vs_dh PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_model_vs_dh)

# The CLI on bad input: a clear error naming file/field/value and a non-zero exit.
add_test(NAME cli_model_prints_joints_and_mass
         COMMAND armbench model ${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf)
set_tests_properties(cli_model_prints_joints_and_mass PROPERTIES
  PASS_REGULAR_EXPRESSION "J4 elbow +revolute +range +-100.000 ..   +10.000 deg.*total mass: ")
foreach(bad negative_mass malformed)
  add_test(NAME cli_model_rejects_${bad}
           COMMAND sh -c "\"$1\" model \"$2\" 2>&1; test $? -ne 0 && echo EXIT_NONZERO" sh
                   $<TARGET_FILE:armbench> ${CMAKE_CURRENT_SOURCE_DIR}/data/${bad}.urdf)
endforeach()
set_tests_properties(cli_model_rejects_negative_mass PROPERTIES
  PASS_REGULAR_EXPRESSION "negative_mass.urdf: field 'link\\[upper_arm\\]/inertial/mass' = '-3.5'.*EXIT_NONZERO")
set_tests_properties(cli_model_rejects_malformed PROPERTIES
  PASS_REGULAR_EXPRESSION "malformed.urdf: field 'robot'.*malformed URDF.*EXIT_NONZERO")

# The committed URDF passes urdfdom's own checker (liburdfdom-tools, installed by scripts/setup).
find_program(CHECK_URDF check_urdf REQUIRED)
add_test(NAME model_urdf_passes_check_urdf COMMAND ${CHECK_URDF} ${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf)
set_tests_properties(model_urdf_passes_check_urdf PROPERTIES
  PASS_REGULAR_EXPRESSION "Successfully Parsed XML" FAIL_REGULAR_EXPRESSION "Error|error")

# The committed URDF loads into KDL (kdl_parser, Debian libkdl-parser-dev, installed by scripts/setup)
# without a warning, and names each material once: what ROS tools (urdfdom, KDL, RViz) see.
find_library(ARMBENCH_KDL_PARSER kdl_parser REQUIRED)
find_library(ARMBENCH_OROCOS_KDL orocos-kdl REQUIRED)
find_library(ARMBENCH_TINYXML2 tinyxml2 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(urdf_kdl_check urdf_kdl_check.cpp)
target_link_libraries(urdf_kdl_check PRIVATE ${ARMBENCH_KDL_PARSER} ${ARMBENCH_OROCOS_KDL} ${ARMBENCH_TINYXML2}
                                             Eigen3::Eigen)
add_test(NAME model_urdf_loads_in_kdl_without_warnings
         COMMAND urdf_kdl_check ${PROJECT_SOURCE_DIR}/models/rvm1_slide.urdf)
set_tests_properties(model_urdf_loads_in_kdl_without_warnings PROPERTIES
  PASS_REGULAR_EXPRESSION "kdl: 8 segments, 6 movable joints, root base_link"
  FAIL_REGULAR_EXPRESSION "WARN|ERROR|defined twice|could not")
# The check is not vacuous: the URDF as it was before (root inertia, carriage_mat twice) fails it.
add_test(NAME model_urdf_kdl_check_flags_root_inertia_and_duplicate_material
         COMMAND sh -c "\"$1\" \"$2\" 2>&1; test $? -ne 0 && echo EXIT_NONZERO" sh
                 $<TARGET_FILE:urdf_kdl_check> ${CMAKE_CURRENT_SOURCE_DIR}/data/root_inertia_and_duplicate_material.urdf)
set_tests_properties(model_urdf_kdl_check_flags_root_inertia_and_duplicate_material PROPERTIES
  PASS_REGULAR_EXPRESSION "root link base_link has an inertia.*material 'carriage_mat' defined twice.*EXIT_NONZERO")
