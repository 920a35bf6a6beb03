# The Python module's tests (python3 -m pytest), run against the module installed into a scratch
# prefix (python.install), not the build tree: ARMBENCH_EXPECT_PREFIX makes conftest.py check it.
# One ctest per test file so that ctest runs them in parallel. About 60 s in total on 2 cores
# (test_run.py's Case 2 runs and the four 1000-sample closed loops dominate).
if(NOT ARMBENCH_BUILD_PYTHON)
  return()
endif()
add_executable(closed_loop_trace closed_loop_trace.cpp)
target_link_libraries(closed_loop_trace PRIVATE armbench_experiment armbench_warnings)

set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_site ${_prefix}/${ARMBENCH_PYTHON_INSTALL_DIR})
add_test(NAME python.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.sh ${PROJECT_BINARY_DIR} ${_prefix})
set_tests_properties(python.install PROPERTIES FIXTURES_SETUP armbench_python_installed LABELS "python"
                     TIMEOUT 300 PASS_REGULAR_EXPRESSION "installed: ")

foreach(t controller model_plant run env examples export)
  add_test(NAME python.${t}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${t} PROPERTIES FIXTURES_REQUIRED armbench_python_installed LABELS "python"
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${_site};PYTHONDONTWRITEBYTECODE=1;ARMBENCH_EXPECT_PREFIX=${_prefix};ARMBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARMBENCH_EXE=${_prefix}/bin/armbench;ARMBENCH_TRACE_EXE=$<TARGET_FILE:closed_loop_trace>;ARMBENCH_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples")
endforeach()

# The benchmark of Plant.step from Python against the C++ loop (bench/bench_python_step.py) runs
# here briefly, to keep it working; its figures come from a full run (README).
add_test(NAME python.bench_step_runs
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/bench_python_step.py --calls 50 --repetitions 1)
set_tests_properties(python.bench_step_runs PROPERTIES FIXTURES_REQUIRED armbench_python_installed LABELS "python"
                     ENVIRONMENT "PYTHONPATH=${_site};PYTHONDONTWRITEBYTECODE=1"
                     PASS_REGULAR_EXPRESSION "ratio python/C\\+\\+: median [0-9.]+")
