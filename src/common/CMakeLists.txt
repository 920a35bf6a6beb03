# armbench_common: the robot's joint layout, the one place where SI and controller units meet,
# and the error type every loader throws. Header-only, no dependencies.
add_library(armbench_common INTERFACE)
target_include_directories(armbench_common INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)

# armbench_params: the parameter schema (declarations, bounds, get/set by dotted key). Standard
# library only: the control core links it.
add_library(armbench_params STATIC parameter_spec.cpp parameter_table.cpp)
target_link_libraries(armbench_params PUBLIC armbench_common PRIVATE armbench_warnings)

# armbench_yaml: strict YAML reading (unknown keys, wrong types and NaN are errors that name the
# file, line and field), and reading a parameter schema from YAML. Used by every loader of a
# configuration file; never by the control core.
find_package(yaml-cpp REQUIRED)
add_library(armbench_yaml STATIC strict_yaml.cpp schema_yaml.cpp)
target_link_libraries(armbench_yaml PUBLIC armbench_common armbench_params yaml-cpp PRIVATE armbench_warnings)
