#pragma once
// What armbench-rt's telemetry thread does with the samples it drains from the real-time ring:
// completes them (tool points) and publishes them on the channels of armbench serve.
//
// Inputs : begin(): the run (case, controller, period, samples, the reference tool points of a
//          Cartesian case); publish(): one LiveSample as the loop pushed it (no tool points; the
//          previous cycle's execution time).
// Outputs: /armbench/joint_states, tracking_error, control_voltage, tool_pose (forward
//          kinematics of the measured joints; the reference's tool point for a Cartesian case, of
//          its joints otherwise), timestamped epoch + k T; every kMetricsEvery samples the running
//          /armbench/cycle_metrics of the samples received so far (experiment::compute_metrics,
//          the simulator's own; samples the ring dropped are missing from it, the final row after
//          the run is the loop's complete record). Counters for the run status.
// Threads: one (the telemetry thread); never the real-time loop.
#include <cstdint>
#include <string>
#include <vector>

#include "experiment/cycle_record.hpp"
#include "experiment/metrics.hpp"
#include "telemetry/live_payloads.hpp"
#include "telemetry/live_sample.hpp"
#include "telemetry/stream_hub.hpp"

namespace armbench::hw {

struct TelemetryRun {
  std::string case_name, controller, out;
  double period_s = 0.005;
  std::size_t samples = 0;
  std::vector<experiment::CartesianSample> tool_reference;  ///< empty: a joint-space case
};

struct PublisherCounters {
  std::uint64_t samples = 0;
  double simulated_s = 0.0;
  double execution_max_us = 0.0;
  std::uint64_t overruns = 0;
};

class SamplePublisher {
 public:
  static constexpr std::uint64_t kMetricsEvery = 100;  ///< 0.5 s at 200 Hz

  explicit SamplePublisher(telemetry::StreamHub& hub) : hub_(hub) {}
  void begin(TelemetryRun run, std::uint64_t epoch_ns);
  void publish(telemetry::LiveSample s);
  /// The rows of the samples received so far (empty before the first).
  std::vector<experiment::MetricsRow> running_metrics() const;
  const PublisherCounters& counters() const noexcept { return counters_; }
  std::uint64_t timestamp_ns(double t) const noexcept;

 private:
  telemetry::StreamHub& hub_;
  TelemetryRun run_;
  std::uint64_t epoch_ns_ = 0;
  experiment::CycleRecord received_;
  PublisherCounters counters_;
};

}  // namespace armbench::hw
