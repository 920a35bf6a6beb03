# The installed C++ package: `cmake --install <build>` puts the controller core and the model,
# plant and experiment libraries (static, position-independent) with their public headers under
# the prefix, an exported CMake package and a pkg-config file for the core:
#   <libdir>/libarmbench_*.a
#   <includedir>/armbench/<layer>/*.hpp        the public headers only (listed below)
#   <libdir>/cmake/armbench/                   armbenchConfig.cmake, ...ConfigVersion.cmake, targets
#   <libdir>/pkgconfig/armbench-control.pc     the controller core (Eigen and the C++ library only)
# A consumer: find_package(armbench 0.1 CONFIG REQUIRED), target_link_libraries(app armbench::control)
# and #include <control/controller_factory.hpp> (the headers include each other by
# <layer>/<file>.hpp, so <includedir>/armbench is the include directory).
#
# Public headers are the ones listed here: what the libraries' interfaces need, closed under
# their #includes (tests/package checks that every one compiles on its own from the installed
# tree). Every other header of src/ is private: not installed, free to change.
# Everything is installed in the `development` component, so the hw preset's Debian package
# (component `rt`, hw/packaging.cmake) stays as it was.
include(CMakePackageConfigHelpers)

set(ARMBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/armbench)
set(ARMBENCH_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/armbench)

# target | exported name (armbench::<name>) | public headers (relative to src/)
set(_armbench_public_common common
    common/config_error.hpp common/parameter_schema.hpp common/parameter_spec.hpp common/robot_layout.hpp
    common/strict_yaml.hpp common/units.hpp)
set(_armbench_public_params params)
set(_armbench_public_yaml yaml)
set(_armbench_public_control control
    control/controller.hpp control/controller_factory.hpp control/controller_kinds.hpp
    control/controller_params.hpp control/controller_schema.hpp)
set(_armbench_public_kinematics kinematics
    kinematics/dh_kinematics.hpp kinematics/dh_row.hpp kinematics/inverse_kinematics.hpp
    kinematics/joint_limits.hpp kinematics/joint_vector.hpp kinematics/rvm1_geometry.hpp
    kinematics/unreachable_error.hpp)
set(_armbench_public_trajectory trajectory
    trajectory/sampled_trajectory.hpp trajectory/trajectory_error.hpp)
set(_armbench_public_model model
    model/actuator_model.hpp model/actuator_schema.hpp model/robot_model.hpp)
set(_armbench_public_plant_options plant_options
    plant/plant_options.hpp plant/plant_options_schema.hpp)
set(_armbench_public_plant plant
    plant/drive_train.hpp plant/robot_plant.hpp)
set(_armbench_public_results_format results_format
    experiment/results_format.hpp)
set(_armbench_public_case case
    experiment/case_config.hpp experiment/cycle_record.hpp experiment/learned_state.hpp
    experiment/metrics.hpp experiment/output_policy.hpp experiment/overrides.hpp experiment/reference.hpp
    experiment/timeseries_csv.hpp)
set(_armbench_public_experiment experiment
    experiment/case_runner.hpp experiment/run_monitor.hpp experiment/run_target.hpp)

set(ARMBENCH_PACKAGE_TARGETS)
foreach(layer common params yaml control kinematics trajectory model plant_options plant results_format case
        experiment)
  set(target armbench_${layer})
  list(POP_FRONT _armbench_public_${layer} export_name)
  # Position-independent: the static libraries link into a consumer's shared library and into the
  # Python module (python/). The numbers do not change (x86-64 SSE2, no FP contraction at -std=c++20).
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  add_library(armbench::${export_name} ALIAS ${target})
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    # armbench_warnings carries compile options only: nothing a consumer links (a static library
    # lists even its PRIVATE dependencies in its exported link interface).
    get_target_property(iface ${target} INTERFACE_LINK_LIBRARIES)
    list(REMOVE_ITEM iface "$<LINK_ONLY:armbench_warnings>")
    set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${iface}")
  endif()
  if(_armbench_public_${layer})
    list(TRANSFORM _armbench_public_${layer} PREPEND ${PROJECT_SOURCE_DIR}/src/)
    target_sources(${target} ${scope} FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/src
                   FILES ${_armbench_public_${layer}})
  endif()
  list(APPEND ARMBENCH_PACKAGE_TARGETS ${target})
endforeach()

install(TARGETS ${ARMBENCH_PACKAGE_TARGETS} EXPORT armbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        FILE_SET HEADERS DESTINATION ${ARMBENCH_INSTALL_INCLUDEDIR} COMPONENT development
        INCLUDES DESTINATION ${ARMBENCH_INSTALL_INCLUDEDIR})
install(EXPORT armbenchTargets NAMESPACE armbench:: DESTINATION ${ARMBENCH_INSTALL_CMAKEDIR}
        COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/armbenchConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/armbenchConfig.cmake INSTALL_DESTINATION ${ARMBENCH_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the interface, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/armbenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/armbenchConfig.cmake ${PROJECT_BINARY_DIR}/armbenchConfigVersion.cmake
        DESTINATION ${ARMBENCH_INSTALL_CMAKEDIR} COMPONENT development)

# pkg-config for the controller core; paths relative to ${prefix} so `cmake --install --prefix`
# anywhere gives a working file.
file(RELATIVE_PATH ARMBENCH_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${CMAKE_CURRENT_LIST_DIR}/armbench-control.pc.in ${PROJECT_BINARY_DIR}/armbench-control.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/armbench-control.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
        COMPONENT development)
