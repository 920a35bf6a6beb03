# armbench_telemetry: the live stream of armbench serve and armbench-rt --telemetry. The Foxglove
# WebSocket protocol v1 (channels, schemas, sessions with bounded per-client queues), the stream
# hub, the HTTP/WebSocket server on Boost.Beast (header-only, Debian libboost-dev), static files,
# the bind/token rule, and the lock-free ring the real-time loop feeds. Depends on neither the
# case runner nor Bullet: the hardware target links it.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(armbench_telemetry STATIC
  exposure.cpp
  foxglove_channels.cpp
  foxglove_session.cpp
  http_response.cpp
  http_server.cpp
  live_payloads.cpp
  static_files.cpp
  stream_hub.cpp)
target_include_directories(armbench_telemetry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_telemetry
  PUBLIC armbench_common Boost::headers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE armbench_warnings)
