# Tests of armbench serve (src/dashboard).
#   test_dashboard          its parts without a network: static files, framing, run requests,
#                           and the runner's monitor (watch without changing numbers, stop mid-run)
#   dashboard.protocol      the npm @foxglove/ws-protocol client against a running serve: every
#                           channel at the advertised rate, control and security (protocol_test.mjs)
#   dashboard.browser       headless Debian chromium (puppeteer-core) on the page (browser_test.mjs)
add_executable(test_dashboard test_dashboard.cpp test_run_monitor.cpp)
target_link_libraries(test_dashboard PRIVATE armbench_dashboard GTest::gtest_main armbench_warnings)
target_compile_definitions(test_dashboard PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_dashboard WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES LABELS "dashboard" TIMEOUT 300 DISCOVERY_TIMEOUT 60)

find_program(ARMBENCH_CHROMIUM NAMES chromium chromium-browser)
if(ARMBENCH_HAVE_WEB)
  add_test(NAME dashboard.protocol
           COMMAND ${ARMBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/protocol_test.mjs $<TARGET_FILE:armbench>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch_protocol)
  # RUN_SERIAL: it compares achieved speeds side by side, which other tests' CPU load would blur.
  set_tests_properties(dashboard.protocol PROPERTIES LABELS "dashboard" TIMEOUT 300 RUN_SERIAL TRUE)
  if(ARMBENCH_CHROMIUM)
    add_test(NAME dashboard.browser
             COMMAND ${ARMBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs $<TARGET_FILE:armbench>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch_browser ${ARMBENCH_CHROMIUM})
    set_tests_properties(dashboard.browser PROPERTIES LABELS "dashboard" TIMEOUT 300)
  endif()
endif()
