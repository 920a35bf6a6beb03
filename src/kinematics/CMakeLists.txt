# armbench_kinematics: D-H forward kinematics, geometric Jacobian and the analytic inverse
# kinematics of the RV-M1 on its slide. Eigen only (plus the header-only common layer).
add_library(armbench_kinematics STATIC
  dh_row.cpp
  dh_kinematics.cpp
  rvm1_geometry.cpp
  inverse_kinematics.cpp)
target_include_directories(armbench_kinematics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(armbench_kinematics PUBLIC armbench_common Eigen3::Eigen PRIVATE armbench_warnings)
