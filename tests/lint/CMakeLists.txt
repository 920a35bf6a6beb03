# The house limits as tests (label lint): every function in src/, hw/src and python/src at most 60 lines and of
# cyclomatic complexity at most 15, every .cpp/.hpp there at most 350 lines (scripts/function_metrics.py,
# libclang on this build's compile_commands.json); and the checker itself reports a fixture's
# function of complexity 16 and one of 61 lines, and not one of complexity 15, and a file of 351
# lines, and not one of 350.
# clang-tidy (.clang-tidy) runs in scripts/lint, not here: it takes minutes per build on 2 cores.
set(_metrics /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/function_metrics.py)
add_test(NAME lint.function_metrics
         COMMAND ${_metrics} -p ${PROJECT_BINARY_DIR} --jobs 2 ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/hw/src
                 ${PROJECT_SOURCE_DIR}/python/src
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME lint.function_metrics_catches
         COMMAND sh -c "\"$@\" --source '${CMAKE_CURRENT_SOURCE_DIR}/over_the_limits.cpp'; test $? -eq 1" sh ${_metrics})
set_tests_properties(lint.function_metrics_catches PROPERTIES
  PASS_REGULAR_EXPRESSION "complexity_sixteen: complexity 16 > 15.*sixty_one_lines: lines 61 > 60"
  FAIL_REGULAR_EXPRESSION "complexity_fifteen")
add_test(NAME lint.file_length_catches
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/file_length_catches.sh ${CMAKE_CURRENT_BINARY_DIR}/file_length
                 ${PROJECT_BINARY_DIR} ${_metrics})
set_tests_properties(lint.function_metrics lint.function_metrics_catches lint.file_length_catches PROPERTIES
                     LABELS lint TIMEOUT 900)
