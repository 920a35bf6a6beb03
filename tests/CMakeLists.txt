find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per layer, each owning its own CMakeLists.txt (src/common is tested through its users).
# ARMBENCH_FAST_TESTS_ONLY (the sanitize preset): only what runs code of the project in seconds is
# built and registered: the unlabelled unit tests and the labels cli, plant and fuzz. The folders
# return before their slow part (labels simulation, regression, hil, package); sweep (whole cases,
# a Slurm cluster), export (whole runs), dashboard (node and chromium), lint (source checks), results
# (the committed CSVs), package and python (an installed prefix) are left out.
set(_test_layers control kinematics trajectory model plant experiment identify render telemetry app fuzz)
if(NOT ARMBENCH_FAST_TESTS_ONLY)
  list(APPEND _test_layers export sweep dashboard lint results package python)
endif()
foreach(layer ${_test_layers})
  add_subdirectory(${layer})
endforeach()
if(ARMBENCH_BUILD_HW)
  add_subdirectory(hw)
endif()
