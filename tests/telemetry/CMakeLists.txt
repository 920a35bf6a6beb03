# Tests of armbench_telemetry (src/telemetry), the protocol side shared by armbench serve and
# armbench-rt --telemetry: files, framing, schemas, payloads, the bind rule, and the real-time
# ring (wrap-around, full -> counted drop, a concurrent producer/consumer stress with checked
# sequence numbers). Unlabelled unit tests: they also run in the sanitize preset.
add_executable(test_telemetry test_telemetry.cpp test_spsc_ring.cpp)
target_link_libraries(test_telemetry PRIVATE armbench_telemetry GTest::gtest_main armbench_warnings)
target_compile_definitions(test_telemetry PRIVATE ARMBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_telemetry WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                     PROPERTIES TIMEOUT 120 DISCOVERY_TIMEOUT 60)
