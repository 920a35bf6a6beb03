# armbench_export: a run directory for MATLAB / Octave (.mat through libmatio) and the fuzzy laws
# as fuzzy inference systems (.fis of the Fuzzy Logic Toolbox, .fll of fuzzylite); `armbench
# export` and the Python module's export() use it. A layer above the case library.
pkg_check_modules(ARMBENCH_MATIO REQUIRED IMPORTED_TARGET matio)
find_package(nlohmann_json REQUIRED)
add_library(armbench_export STATIC
  fuzzy_system_files.cpp
  controller_fuzzy_systems.cpp
  mat_file.cpp
  run_export.cpp)
target_link_libraries(armbench_export
  PUBLIC armbench_case armbench_control
  PRIVATE PkgConfig::ARMBENCH_MATIO nlohmann_json::nlohmann_json armbench_warnings)
set_target_properties(armbench_export PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module
