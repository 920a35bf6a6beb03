#pragma once
// The JSON payloads of the live channels (foxglove_channels.hpp), from one LiveSample or from a
// cycle's metrics rows; each carries every required field of its channel's schema.
//
// Inputs : a LiveSample (live_sample.hpp); a controller, cycle and its metrics rows: CycleMetric,
//          or any row type with the same members (experiment::MetricsRow, the simulator's).
// Outputs: JSON text, one message of its channel.
// Units  : as LiveSample: mm (J1) and degrees, volts, seconds; tool point in mm.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "telemetry/live_sample.hpp"

namespace armbench::telemetry {

/// One row of /armbench/cycle_metrics (the simulator's metrics.csv row, or a running one).
struct CycleMetric {
  std::string channel, unit;
  double rms_error = 0.0, max_abs_error = 0.0;
  std::optional<double> control_max_abs;  ///< V; empty for a Cartesian channel
};

std::string joint_states_payload(const LiveSample& s);
std::string tracking_error_payload(const LiveSample& s);  ///< e = theta_r - theta_y
std::string control_voltage_payload(const LiveSample& s);
std::string tool_pose_payload(const LiveSample& s);  ///< only meaningful when s.has_tool

template <class Row>
std::string cycle_metrics_payload(std::string_view controller, int cycle, const std::vector<Row>& rows) {
  nlohmann::json list = nlohmann::json::array();
  for (const Row& r : rows)
    list.push_back(
        {{"channel", r.channel},
         {"unit", r.unit},
         {"rms_error", r.rms_error},
         {"max_abs_error", r.max_abs_error},
         {"control_max_abs_V", r.control_max_abs ? nlohmann::json(*r.control_max_abs) : nlohmann::json(nullptr)}});
  return nlohmann::json{{"controller", controller}, {"cycle", cycle}, {"rows", list}}.dump();
}

}  // namespace armbench::telemetry
