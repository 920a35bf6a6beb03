# Fuzz targets of the input readers (issue 12): one fuzz_<name>.cpp each, defining
# LLVMFuzzerTestOneInput, sharing the oracle of fuzz_support.hpp.
#   case_yaml       experiments/caseN.yaml (experiment::load_case)
#   actuator_yaml   models/*.actuators.yaml (model::load_actuators, write-back round trip)
#   thresholds_yaml experiments/thresholds.yaml (experiment::load_thresholds)
#   rt_yaml         hw/config/rt.yaml (hw::load_hw_config; built with hw/)
#   urdf            models/*.urdf (model::load_urdf)
#   learned_state   learned_<controller>.txt (experiment::load_learned_state_file, round trip)
#   cli             the armbench command line (app::CliProgram::parse, one argument per line)
# With ARMBENCH_BUILD_FUZZ (clang; the sanitize preset) each links libFuzzer (-fsanitize=fuzzer) and
# scripts/fuzz TARGET SECONDS fuzzes it; otherwise each links replay_main.cpp. In both, ctest
# fuzz.<name>.replay runs it once on every seed (the committed inputs below and corpus/<name>/) and
# every input a fuzzing run found a bug with (regressions/<name>/, kept after the fix).
set(_fuzz_src ${PROJECT_SOURCE_DIR})
set(seeds_case_yaml ${_fuzz_src}/experiments/case1.yaml ${_fuzz_src}/experiments/case2.yaml
    ${_fuzz_src}/experiments/case3.yaml)
file(GLOB seeds_actuator_yaml ${_fuzz_src}/models/*.actuators.yaml)
set(seeds_thresholds_yaml ${_fuzz_src}/experiments/thresholds.yaml)
set(seeds_rt_yaml ${_fuzz_src}/hw/config/rt.yaml)
file(GLOB seeds_urdf ${_fuzz_src}/models/*.urdf ${PROJECT_SOURCE_DIR}/tests/model/data/*.urdf)
file(GLOB seeds_learned_state ${_fuzz_src}/results/case1/learned_*.txt)
set(seeds_cli "")

set(_fuzz_libs_case_yaml armbench_case)
set(_fuzz_libs_actuator_yaml armbench_model)
set(_fuzz_libs_thresholds_yaml armbench_case)
set(_fuzz_libs_rt_yaml armbench_rt_core)
set(_fuzz_libs_urdf armbench_model)
set(_fuzz_libs_learned_state armbench_case)
set(_fuzz_libs_cli armbench_cli)

set(_fuzz_targets case_yaml actuator_yaml thresholds_yaml urdf learned_state cli)
if(ARMBENCH_BUILD_HW)
  list(APPEND _fuzz_targets rt_yaml)
endif()

if(NOT ARMBENCH_BUILD_FUZZ)
  add_library(armbench_fuzz_replay_main OBJECT replay_main.cpp)
  target_link_libraries(armbench_fuzz_replay_main PRIVATE armbench_warnings)
endif()

foreach(name ${_fuzz_targets})
  set(target fuzz_${name})
  if(ARMBENCH_BUILD_FUZZ)
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} fuzz_${name}.cpp $<TARGET_OBJECTS:armbench_fuzz_replay_main>)
  endif()
  target_link_libraries(${target} PRIVATE ${_fuzz_libs_${name}} armbench_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  file(GLOB _extra ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/* ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  set(_seeds ${seeds_${name}} ${_extra})
  # The seed list scripts/fuzz starts each fuzzing run from (one path per line).
  list(JOIN _seeds "\n" _seed_lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}.seeds "${_seed_lines}\n")
  add_test(NAME fuzz.${name}.replay COMMAND ${target} ${_seeds})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
