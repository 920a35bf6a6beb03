# Tests of armbench_telemetry (src/telemetry), the protocol side shared by armbench serve and
# armbench-rt --telemetry: files, framing, schemas, payloads, the bind rule, and the real-time
# ring (wrap-around, full -> counted drop, a concurrent producer/consumer stress with checked
# sequence numbers). Unlabelled unit tests: they also run in the sanitize preset.
add_executable(test_telemetry test_telemetry.cpp test_spsc_ring.cpp)
target_link_libraries(test_telemetry PRIVATE armbench_telemetry GTest::gtest_main armbench_warnings)
target_compile_definitions(test_telemetry PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_telemetry WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# The real-time feed of armbench-rt (hw/src/live_feed.hpp, header-only on armbench_telemetry)
# allocates nothing: its own executable, it replaces the global operator new to count.
add_executable(test_telemetry_alloc test_feed_no_allocation.cpp)
target_include_directories(test_telemetry_alloc PRIVATE ${PROJECT_SOURCE_DIR}/hw/src)
target_link_libraries(test_telemetry_alloc PRIVATE armbench_telemetry GTest::gtest GTest::gtest_main armbench_warnings)
gtest_discover_tests(test_telemetry_alloc PROPERTIES TIMEOUT 60 DISCOVERY_TIMEOUT 60)

# telemetry.rt_protocol: armbench-rt --telemetry on the virtual card through the npm Foxglove client
# (rt_protocol_test.mjs; about 10 s: real-time runs of 4, 1.5 and 1.5 s). Labels dashboard and hil.
if(NOT ARMBENCH_FAST_TESTS_ONLY AND ARMBENCH_HAVE_WEB AND TARGET armbench-rt AND NOT ARMBENCH_PCI8136_LIB)
  add_test(NAME telemetry.rt_protocol
           COMMAND ${ARMBENCH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/rt_protocol_test.mjs $<TARGET_FILE:armbench-rt>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch_rt_protocol)
  # RUN_SERIAL: a real-time run shares the two cores with nothing else of the suite (as test_hw_hil).
  set_tests_properties(telemetry.rt_protocol PROPERTIES LABELS "dashboard;hil" TIMEOUT 120 RUN_SERIAL TRUE)
endif()
