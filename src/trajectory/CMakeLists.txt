# armbench_trajectory: cubic joint-space paths through via points, the rest-to-rest cubic profile,
# Cartesian polylines with cubic timing per segment, fixed-rate sampling, and sampling of a
# Cartesian path through the inverse kinematics into joint references (controller units).
add_library(armbench_trajectory STATIC
  cubic_via_path.cpp
  cartesian_polyline.cpp
  joint_reference_table.cpp
  tool_point_joint_path.cpp)
target_include_directories(armbench_trajectory PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(armbench_trajectory PUBLIC armbench_kinematics armbench_common Eigen3::Eigen
                      PRIVATE armbench_warnings)
