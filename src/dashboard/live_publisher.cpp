#include "dashboard/live_publisher.hpp"

#include <algorithm>
#include <cmath>

#include "dashboard/record_sample.hpp"
#include "telemetry/live_payloads.hpp"

namespace armbench::dashboard {

namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kMaxLag = std::chrono::milliseconds(200);
constexpr std::uint64_t kTickEvery = 100;  // published samples between status ticks (0.5 s at 200 Hz)
}  // namespace

LivePublisher::LivePublisher(telemetry::StreamHub& hub, double speed, double sample_period_s, std::uint64_t epoch_ns,
                             std::function<void()> on_tick)
    : hub_(hub), period_(sample_period_s), epoch_ns_(epoch_ns), on_tick_(std::move(on_tick)), speed_(speed) {}

std::size_t LivePublisher::stream_step(double speed) {
  return static_cast<std::size_t>(std::max(1.0, std::floor(speed)));
}

bool LivePublisher::on_sample(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.wait(lock, [&] { return !paused_ || stopped_; });
  if (stopped_) return false;
  const Clock::time_point now = Clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
  }
  last_sample_ = now;
  JobClock& clock = clocks_[rec.controller];
  if (clock.samples == 0 || now - clock.due > kMaxLag) clock.due = now;
  clock.due += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_ / speed_));
  clock.simulated_s += period_;
  const bool stream = ++clock.samples % stream_step(speed_) == 0;
  const double simulated = clock.simulated_s;
  const Clock::time_point due = clock.due;
  const bool tick = stream && ++published_ % kTickEvery == 0;
  lock.unlock();
  if (stream) publish(rec, samples_per_cycle, simulated);
  if (tick && on_tick_) on_tick_();
  lock.lock();
  wake_.wait_until(lock, due, [&] { return stopped_; });
  return !stopped_;
}

void LivePublisher::publish(const experiment::CycleRecord& rec, std::size_t n, double simulated_s) {
  const std::uint64_t ts = epoch_ns_ + static_cast<std::uint64_t>(std::llround(simulated_s * 1e9));
  using telemetry::Channel;
  const telemetry::LiveSample s = live_sample(rec, n);
  hub_.publish(Channel::joint_states, ts, telemetry::joint_states_payload(s));
  hub_.publish(Channel::tracking_error, ts, telemetry::tracking_error_payload(s));
  hub_.publish(Channel::control_voltage, ts, telemetry::control_voltage_payload(s));
  hub_.publish(Channel::tool_pose, ts, telemetry::tool_pose_payload(s));
}

void LivePublisher::on_cycle(const experiment::CycleRecord& rec, const std::vector<experiment::MetricsRow>& rows) {
  std::uint64_t ts = epoch_ns_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ts += static_cast<std::uint64_t>(std::llround(clocks_[rec.controller].simulated_s * 1e9));
  }
  hub_.publish(telemetry::Channel::cycle_metrics, ts,
               telemetry::cycle_metrics_payload(rec.controller, rec.cycle, rows));
  if (on_tick_) on_tick_();
}

void LivePublisher::set_paused(bool paused) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (paused == paused_) return;
    paused_ = paused;
    if (paused)
      pause_start_ = Clock::now();
    else if (started_)
      paused_total_ += Clock::now() - pause_start_;
  }
  wake_.notify_all();
}

void LivePublisher::set_speed(double speed) {
  std::lock_guard<std::mutex> lock(mutex_);
  speed_ = speed;
}

void LivePublisher::request_stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
  }
  wake_.notify_all();
}

bool LivePublisher::paused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return paused_;
}

double LivePublisher::speed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_;
}

double LivePublisher::stream_rate_hz() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speed_ / period_ / static_cast<double>(stream_step(speed_));
}

double LivePublisher::simulated_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  double s = 0.0;
  for (const auto& [name, c] : clocks_) s = std::max(s, c.simulated_s);
  return s;
}

double LivePublisher::wall_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!started_) return 0.0;
  const Clock::time_point end = paused_ ? pause_start_ : last_sample_;  // not the writing of the outputs
  return std::chrono::duration<double>(end - start_ - paused_total_).count();
}

}  // namespace armbench::dashboard
