# The experiment layer, two targets:
#   armbench_case        case YAML -> configs, reference generation (trajectory + IK), controller
#                        construction, metrics, CSV / learned-state / manifest writing, thresholds,
#                        paper comparison. NO Bullet: the hardware target links it too.
#   armbench_experiment  the simulator runner: drives plant::RobotPlant under a zero-order hold.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
pkg_check_modules(ARMBENCH_VER_URDFDOM QUIET urdfdom)
pkg_check_modules(ARMBENCH_VER_BULLET QUIET bullet-float64)
pkg_check_modules(ARMBENCH_VER_YAMLCPP QUIET yaml-cpp)

# armbench_results_format: the results directory's file and column names, for every writer and
# reader (the runners, armbench-rt, the renderer). Needs only the joint labels.
add_library(armbench_results_format STATIC results_format.cpp)
target_link_libraries(armbench_results_format PUBLIC armbench_common PRIVATE armbench_warnings)

add_library(armbench_case STATIC
  case_config.cpp
  overrides.cpp
  controller_yaml.cpp
  reference.cpp
  metrics.cpp
  timeseries_csv.cpp
  staging_dir.cpp
  staging_cleanup.cpp
  manifest.cpp
  resolved_config.cpp
  provenance.cpp
  thresholds.cpp
  paper_comparison.cpp
  learned_state.cpp
  results_report.cpp
  cli_support.cpp
  output_policy.cpp)
target_link_libraries(armbench_case
  PUBLIC armbench_common armbench_yaml armbench_control armbench_kinematics armbench_trajectory
         armbench_model armbench_plant_options armbench_results_format nlohmann_json::nlohmann_json
         Eigen3::Eigen Threads::Threads
  PRIVATE OpenSSL::Crypto armbench_warnings)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type_upper)
target_compile_definitions(armbench_case PRIVATE
  ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ARMBENCH_VERSION="${PROJECT_VERSION}"
  ARMBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  ARMBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type_upper}}"
  ARMBENCH_YAMLCPP_VERSION="${ARMBENCH_VER_YAMLCPP_VERSION}"
  ARMBENCH_URDFDOM_VERSION="${ARMBENCH_VER_URDFDOM_VERSION}"
  ARMBENCH_BULLET_VERSION="${ARMBENCH_VER_BULLET_VERSION}")

add_library(armbench_experiment STATIC
  simulation_runner.cpp
  case_runner.cpp
  reproduction.cpp
  readings_health.cpp
  readings_runner.cpp
  run_target.cpp)
pkg_check_modules(ARMBENCH_EXP_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
target_link_libraries(armbench_experiment
  PUBLIC armbench_case armbench_plant Threads::Threads
  PRIVATE PkgConfig::ARMBENCH_EXP_BULLET armbench_warnings)

