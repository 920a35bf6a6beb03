# Tests that the plant is physics: Bullet frames vs URDF (and D-H), a free pendulum against its
# analytic period and energy, static gravity torques, backlash, friction break-away, saturation,
# encoders, determinism.
add_executable(test_plant
  test_multibody_frames.cpp
  test_pendulum.cpp
  test_gravity_torque.cpp
  test_drive_train.cpp
  test_robot_plant.cpp
  test_multibody_stepping.cpp)
target_link_libraries(test_plant PRIVATE armbench_plant_bullet GTest::gtest_main armbench_warnings)
target_compile_definitions(test_plant PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(test_plant PRIVATE armbench_kinematics)
gtest_discover_tests(test_plant PROPERTIES LABELS "plant")

# Cross-engine check: the Bullet multibody against MuJoCo on the same URDF and the same joint
# torques. MuJoCo is a test/benchmark dependency only (tests/plant/mujoco_reference.hpp).
find_package(mujoco 2.2 REQUIRED)
add_executable(test_cross_engine test_cross_engine.cpp mujoco_reference.cpp)
target_link_libraries(test_cross_engine PRIVATE armbench_plant mujoco::mujoco GTest::gtest_main armbench_warnings)
target_compile_definitions(test_cross_engine PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_cross_engine PROPERTIES LABELS "plant")
