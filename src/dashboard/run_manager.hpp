#pragma once
// The dashboard's one run at a time: starts a planned run on its own thread, pauses, resumes,
// changes its speed, stops it, and remembers the runs of this session.
//
// Inputs : RunPlans (run_request.hpp), commands from the HTTP API, the stream hub.
// Work   : the run is experiment::run_case with a LivePublisher as its monitor, so its output
//          directory is exactly `armbench run`'s (a stop writes the completed cycles, manifest
//          "stopped_early"). `before_publish` (the pictures of `armbench run`) is given by the
//          program. The state goes out on the run_status channel at every change and about twice
//          a second while running.
// Errors : start() while a run is going throws Busy; a failed run's message is kept in its summary.
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "dashboard/live_publisher.hpp"
#include "dashboard/run_request.hpp"
#include "telemetry/stream_hub.hpp"

namespace armbench::dashboard {

class Busy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunManager {
 public:
  using BeforePublish =
      std::function<void(const std::filesystem::path& case_file, const std::filesystem::path& staged)>;
  RunManager(telemetry::StreamHub& hub, BeforePublish before_publish);
  ~RunManager();  ///< stops a run in progress (its completed cycles are written) and waits for it
  RunManager(const RunManager&) = delete;
  RunManager& operator=(const RunManager&) = delete;

  void start(RunPlan plan);  ///< from one thread (the server's)
  bool pause(bool paused);   ///< false when nothing runs
  bool set_speed(double speed);
  bool stop();
  bool busy() const;
  int next_serial() const;

  nlohmann::json status() const;   ///< the run_status payload
  nlohmann::json history() const;  ///< this session's runs, newest last
  void publish_status();

 private:
  struct Summary {
    std::string id, case_name, state, message;
    std::filesystem::path out;
    std::vector<std::string> controllers;
    double simulated_s = 0.0, wall_s = 0.0;
  };
  void run(const RunPlan& plan);  // plan: held by the run thread's lambda
  nlohmann::json status_locked() const;

  telemetry::StreamHub& hub_;
  BeforePublish before_publish_;
  mutable std::mutex mutex_;
  std::thread thread_;
  std::unique_ptr<LivePublisher> publisher_;
  std::vector<Summary> runs_;
  bool running_ = false;
  int serial_ = 1;
};

}  // namespace armbench::dashboard
