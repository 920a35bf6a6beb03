#include "sample_publisher.hpp"

#include <algorithm>
#include <cmath>

#include "experiment/metrics.hpp"
#include "experiment/reference.hpp"

namespace armbench::hw {

using telemetry::Channel;

void SamplePublisher::begin(TelemetryRun run, std::uint64_t epoch_ns) {
  run_ = std::move(run);
  epoch_ns_ = epoch_ns;
  counters_ = {};
  received_ = {};
  received_.controller = run_.controller;
  received_.cycle = 1;
  received_.cartesian = !run_.tool_reference.empty();
  received_.reserve(run_.samples);  // no growth (and no large reallocation) while the run goes
}

std::uint64_t SamplePublisher::timestamp_ns(double t) const noexcept {
  return epoch_ns_ + static_cast<std::uint64_t>(std::llround(std::max(0.0, t) * 1e9));
}

void SamplePublisher::publish(telemetry::LiveSample s) {
  s.has_tool = true;
  s.tool_measured = experiment::tool_point_mm(s.position);
  s.tool_reference = run_.tool_reference.empty()
                         ? experiment::tool_point_mm(s.reference)
                         : run_.tool_reference[std::min<std::size_t>(s.k, run_.tool_reference.size() - 1)];
  const std::uint64_t ts = timestamp_ns(s.t);
  if (hub_.clients() > 0) {  // no one to send to: no payloads built
    hub_.publish(Channel::joint_states, ts, telemetry::joint_states_payload(s));
    hub_.publish(Channel::tracking_error, ts, telemetry::tracking_error_payload(s));
    hub_.publish(Channel::control_voltage, ts, telemetry::control_voltage_payload(s));
    hub_.publish(Channel::tool_pose, ts, telemetry::tool_pose_payload(s));
  }

  received_.t.push_back(s.t);
  received_.reference.push_back(s.reference);
  received_.measured.push_back(s.position);
  received_.command.push_back(s.total);
  received_.fuzzy.push_back(s.fuzzy);
  received_.network.push_back(s.network);
  if (received_.cartesian) {
    received_.tool_reference.push_back(s.tool_reference);
    received_.tool_measured.push_back(s.tool_measured);
  }
  ++counters_.samples;
  counters_.simulated_s = s.t;
  if (s.prev_execution_ns >= 0)
    counters_.execution_max_us = std::max(counters_.execution_max_us, static_cast<double>(s.prev_execution_ns) * 1e-3);
  if (s.prev_overrun) ++counters_.overruns;
  if (counters_.samples % kMetricsEvery == 0)
    hub_.publish(Channel::cycle_metrics, ts, telemetry::cycle_metrics_payload(run_.controller, 1, running_metrics()));
}

std::vector<experiment::MetricsRow> SamplePublisher::running_metrics() const {
  if (received_.size() == 0) return {};
  return experiment::compute_metrics(run_.case_name, received_);
}

}  // namespace armbench::hw
