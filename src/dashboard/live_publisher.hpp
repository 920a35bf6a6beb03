#pragma once
// The run monitor of armbench serve (experiment/run_monitor.hpp): paces the simulation to real
// time (the paper's 200 Hz) or N times faster, pauses and stops it, and publishes its samples to
// the stream hub.
//
// Inputs : the hub, the requested speed (simulated s per wall s, in (0, kMaxSpeed]), the control
//          period, the wall-clock epoch (ns) the message timestamps count from.
// Pacing : each job (controller) keeps its own clock: sample n is due at start + n T / speed; a
//          job more than kMaxLag behind restarts its clock (no burst to catch up after a pause
//          or a stall). Pause blocks the job threads in on_sample; stop wakes them and makes
//          on_sample return false (the runner then writes the completed cycles).
// Stream : every stream_step-th sample of each controller (step = floor(speed), at least 1: at
//          most 200 messages per s per channel and controller), on joint_states, tracking_error,
//          control_voltage and tool_pose, timestamped epoch + simulated time; every completed
//          cycle on cycle_metrics; `on_tick` about twice a second (the run status).
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>

#include "experiment/run_monitor.hpp"
#include "telemetry/stream_hub.hpp"

namespace armbench::dashboard {

inline constexpr double kMaxSpeed = 1000.0;

class LivePublisher final : public experiment::RunMonitor {
 public:
  LivePublisher(telemetry::StreamHub& hub, double speed, double sample_period_s, std::uint64_t epoch_ns,
                std::function<void()> on_tick);

  bool on_sample(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) override;
  void on_cycle(const experiment::CycleRecord& rec, const std::vector<experiment::MetricsRow>& rows) override;

  void set_paused(bool paused);
  void set_speed(double speed);
  void request_stop();
  bool paused() const;
  double speed() const;
  double stream_rate_hz() const;  ///< live messages per s, per channel and controller
  double simulated_s() const;     ///< the furthest job's simulated time
  double wall_s() const;          ///< first to latest sample, pauses excluded

 private:
  struct JobClock {
    std::chrono::steady_clock::time_point due;
    double simulated_s = 0.0;
    std::uint64_t samples = 0;
  };
  static std::size_t stream_step(double speed);
  void publish(const experiment::CycleRecord& rec, std::size_t samples_per_cycle, double simulated_s);

  telemetry::StreamHub& hub_;
  double period_;
  std::uint64_t epoch_ns_;
  std::function<void()> on_tick_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::string, JobClock> clocks_;
  double speed_;
  bool paused_ = false, stopped_ = false, started_ = false;
  std::chrono::steady_clock::time_point start_, pause_start_, last_sample_;
  std::chrono::steady_clock::duration paused_total_{};
  std::uint64_t published_ = 0;
};

}  // namespace armbench::dashboard
