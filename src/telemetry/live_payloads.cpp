#include "telemetry/live_payloads.hpp"

#include <nlohmann/json.hpp>

namespace armbench::telemetry {

namespace {

using nlohmann::json;

// Who and when, at the head of every live payload (sample_schema in foxglove_channels.cpp).
json head(const LiveSample& s) {
  return {{"controller", s.controller_name()}, {"cycle", s.cycle}, {"k", s.k}, {"samples", s.samples}, {"t", s.t}};
}

json point(const Point& p) { return {{"x", p[0]}, {"y", p[1]}, {"z", p[2]}}; }

}  // namespace

std::string joint_states_payload(const LiveSample& s) {
  json j = head(s);
  j["reference"] = s.reference;
  j["position"] = s.position;
  return j.dump();
}

std::string tracking_error_payload(const LiveSample& s) {
  json j = head(s);
  Joints e{};
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = s.reference[i] - s.position[i];
  j["error"] = e;
  return j.dump();
}

std::string control_voltage_payload(const LiveSample& s) {
  json j = head(s);
  j["fuzzy"] = s.fuzzy;
  j["network"] = s.network;
  j["total"] = s.total;
  return j.dump();
}

std::string tool_pose_payload(const LiveSample& s) {
  json j = head(s);
  j["reference"] = point(s.tool_reference);
  j["measured"] = point(s.tool_measured);
  return j.dump();
}

}  // namespace armbench::telemetry
