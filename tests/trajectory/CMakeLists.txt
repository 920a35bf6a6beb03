# Trajectory tests: cubic via paths (through the vias, C1 / C2, zero end velocities), the
# rest-to-rest profile, Cartesian segments on their straight lines, sampling, and Cartesian paths
# sampled through the inverse kinematics.
add_executable(test_trajectory test_cubic_via_path.cpp test_cartesian_path.cpp)
target_link_libraries(test_trajectory PRIVATE armbench_trajectory GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_trajectory)
