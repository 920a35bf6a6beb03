# armbench_dashboard: `armbench serve`, the live dashboard (HTTP, the Foxglove WebSocket
# protocol, the run manager) on Boost.Beast (header-only, Debian libboost-dev). Uses the
# simulator runner through its monitor (experiment/run_monitor.hpp); nothing below depends on it.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(armbench_dashboard STATIC
  foxglove_channels.cpp
  foxglove_session.cpp
  http_routes.cpp
  http_server.cpp
  live_publisher.cpp
  run_manager.cpp
  run_parameters.cpp
  run_request.cpp
  serve.cpp
  static_files.cpp
  stream_hub.cpp)
target_include_directories(armbench_dashboard PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(armbench_dashboard
  PUBLIC armbench_experiment Boost::headers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE armbench_warnings)
