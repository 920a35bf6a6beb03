# armbench_identify: closed-loop identification of the plant's parameters (README.md), a layer
# above the experiment runner and below the app. NLopt provides the local optimizers.
find_package(NLopt REQUIRED)
add_library(armbench_identify STATIC
  recorded_series.cpp
  plant_keys.cpp
  spec_reader.cpp
  spec_experiments.cpp
  parameter_space.cpp
  evaluator.cpp
  evaluation_cache.cpp
  search.cpp
  sensitivity.cpp
  report.cpp
  report_markdown.cpp
  identification.cpp)
target_include_directories(armbench_identify PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_identify
  PUBLIC armbench_experiment
  PRIVATE NLopt::nlopt Eigen3::Eigen armbench_warnings)
