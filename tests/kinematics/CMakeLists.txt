# Kinematics tests: FK anchors, Jacobian vs finite differences, IK round trips and the paper's
# Case 2 / Case 3 targets, unreachable targets; plus the fk/ik CLI first-line format.
add_executable(test_kinematics test_forward_kinematics.cpp test_inverse_kinematics.cpp)
target_link_libraries(test_kinematics PRIVATE armbench_kinematics GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_kinematics)
