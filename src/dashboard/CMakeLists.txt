# armbench_dashboard: `armbench serve`, the live dashboard: its HTTP API (http_routes), the run
# manager and the paced runs it publishes (live_publisher, record_sample). The protocol server
# (Foxglove channels, sessions, stream hub, HTTP/WebSocket server, static files) is
# armbench_telemetry (src/telemetry), shared with armbench-rt --telemetry. Uses the simulator
# runner through its monitor (experiment/run_monitor.hpp).
add_library(armbench_dashboard STATIC
  http_routes.cpp
  live_publisher.cpp
  record_sample.cpp
  run_manager.cpp
  run_parameters.cpp
  run_request.cpp
  serve.cpp)
target_include_directories(armbench_dashboard PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_dashboard
  PUBLIC armbench_telemetry armbench_experiment
  PRIVATE armbench_warnings)
