#include "dashboard/run_manager.hpp"

#include <algorithm>
#include <chrono>

#include "experiment/case_runner.hpp"

namespace armbench::dashboard {

using nlohmann::json;

RunManager::RunManager(telemetry::StreamHub& hub, BeforePublish before_publish)
    : hub_(hub), before_publish_(std::move(before_publish)) {}

RunManager::~RunManager() {
  stop();
  if (thread_.joinable()) thread_.join();
}

void RunManager::start(RunPlan plan) {
  std::thread previous;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) throw Busy("a run is in progress (" + runs_.back().id + "); stop it first");
    previous = std::move(thread_);
  }
  // The previous run has finished; its thread may still be publishing its last status, which
  // takes the lock: joined without holding it. Runs are started from the server's one thread only.
  if (previous.joinable()) previous.join();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto epoch_ns = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
  publisher_ =
      std::make_unique<LivePublisher>(hub_, plan.speed, plan.sample_period_s, epoch_ns, [this] { publish_status(); });
  plan.options.monitor = publisher_.get();
  if (before_publish_)
    plan.options.before_publish = [this, file = plan.case_file](const std::filesystem::path& staged) {
      before_publish_(file, staged);
    };
  Summary s;
  s.id = plan.id;
  s.case_name = plan.case_name;
  s.state = "running";
  s.out = plan.options.out;
  s.controllers = plan.controllers;
  runs_.push_back(std::move(s));
  running_ = true;
  ++serial_;
  thread_ = std::thread([this, plan = std::move(plan)]() { run(plan); });
}

void RunManager::run(const RunPlan& plan) {
  publish_status();
  std::string state = "finished", message;
  try {
    const experiment::CaseResult r = experiment::run_case(plan.case_file, plan.options);
    if (r.stopped_early) state = "stopped";
    message = "wrote " + r.dir.string();
  } catch (const std::exception& e) {
    state = "failed";
    message = e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Summary& s = runs_.back();
    s.state = state;
    s.message = message;
    s.simulated_s = publisher_->simulated_s();
    s.wall_s = publisher_->wall_s();
    running_ = false;
  }
  publish_status();
}

bool RunManager::pause(bool paused) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_) return false;
  publisher_->set_paused(paused);
  runs_.back().state = paused ? "paused" : "running";
  return true;
}

bool RunManager::set_speed(double speed) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_) return false;
  publisher_->set_speed(speed);
  return true;
}

bool RunManager::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_) return false;
  publisher_->request_stop();
  return true;
}

bool RunManager::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

int RunManager::next_serial() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return serial_;
}

json RunManager::status_locked() const {
  if (runs_.empty()) return {{"state", "idle"}, {"dropped", hub_.dropped()}};
  const Summary& s = runs_.back();
  json j = {{"state", s.state},
            {"run_id", s.id},
            {"case", s.case_name},
            {"output", "/runs/" + s.id + "/"},
            {"message", s.message},
            {"dropped", hub_.dropped()},
            {"controllers", s.controllers}};
  if (publisher_) {
    j["speed"] = publisher_->speed();
    j["stream_rate_hz"] = publisher_->stream_rate_hz();
    j["simulated_s"] = publisher_->simulated_s();
    j["wall_s"] = publisher_->wall_s();
  }
  return j;
}

json RunManager::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_locked();
}

namespace {
// The files of a finished run's directory, for the page's links (none while it is staged).
json files_of(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file(ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

json RunManager::history() const {
  std::lock_guard<std::mutex> lock(mutex_);
  json list = json::array();
  for (const Summary& s : runs_)
    list.push_back({{"id", s.id},
                    {"files", files_of(s.out)},
                    {"case", s.case_name},
                    {"state", s.state},
                    {"message", s.message},
                    {"controllers", s.controllers},
                    {"output", "/runs/" + s.id + "/"},
                    {"simulated_s", s.simulated_s},
                    {"wall_s", s.wall_s}});
  return list;
}

void RunManager::publish_status() {
  const auto now = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
  hub_.publish(telemetry::Channel::run_status, now, status().dump());
}

}  // namespace armbench::dashboard
