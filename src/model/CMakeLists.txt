# armbench_model: the immutable robot description (URDF via urdfdom) and the actuator data (YAML).
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_library(armbench_model STATIC robot_model.cpp urdf_reader.cpp actuator_model.cpp actuator_schema.cpp
            actuator_writer.cpp)
target_link_libraries(armbench_model
  PUBLIC armbench_common armbench_params Eigen3::Eigen
  PRIVATE armbench_yaml PkgConfig::URDFDOM armbench_warnings)

# The model files are data the program needs at run time: install them and tell the program where.
set(ARMBENCH_MODELS_INSTALL_DIR ${CMAKE_INSTALL_FULL_DATADIR}/armbench/models)
target_compile_definitions(armbench_model PUBLIC ARMBENCH_MODELS_INSTALL_DIR="${ARMBENCH_MODELS_INSTALL_DIR}"
  # The source tree's copy, for tests and benchmarks run from the build tree (not for an installed consumer).
  $<BUILD_INTERFACE:ARMBENCH_MODELS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/models">)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/armbench/models
        FILES_MATCHING PATTERN "*.urdf" PATTERN "*.yaml" PATTERN "*.md")
