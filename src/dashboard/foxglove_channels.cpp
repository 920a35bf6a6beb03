#include "dashboard/foxglove_channels.hpp"

#include <array>

#include "common/robot_layout.hpp"
#include "experiment/reference.hpp"

namespace armbench::dashboard {

namespace {

using nlohmann::json;

json joints_schema(const std::string& what) {
  return {{"type", "array"},
          {"items", {{"type", "number"}}},
          {"minItems", kNumJoints},
          {"maxItems", kNumJoints},
          {"description", what + ", J1..J6 (J1 in mm, J2..J6 in deg unless stated)"}};
}

json point_schema(const std::string& what) {
  return {{"type", "object"},
          {"description", what + " (mm, robot base frame)"},
          {"properties", {{"x", {{"type", "number"}}}, {"y", {{"type", "number"}}}, {"z", {{"type", "number"}}}}},
          {"required", {"x", "y", "z"}}};
}

// Every live payload starts with who and when: controller, cycle, sample index, time in the cycle.
json sample_schema(const std::string& title, json properties) {
  json props = {{"controller", {{"type", "string"}}},
                {"cycle", {{"type", "integer"}, {"minimum", 1}}},
                {"k", {{"type", "integer"}, {"minimum", 0}, {"description", "sample index in the cycle"}}},
                {"samples", {{"type", "integer"}, {"minimum", 1}, {"description", "samples in a cycle"}}},
                {"t", {{"type", "number"}, {"description", "s since the start of the cycle"}}}};
  json required = {"controller", "cycle", "k", "samples", "t"};
  for (auto& [key, value] : properties.items()) {
    props[key] = value;
    required.push_back(key);
  }
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", title},
          {"type", "object"},
          {"properties", props},
          {"required", required}};
}

json metrics_schema() {
  json row = {{"type", "object"},
              {"properties",
               {{"channel", {{"type", "string"}}},
                {"unit", {{"type", "string"}}},
                {"rms_error", {{"type", "number"}}},
                {"max_abs_error", {{"type", "number"}}},
                {"control_max_abs_V", {{"type", json::array({"number", "null"})}}}}}};
  json s = sample_schema("armbench.CycleMetrics", {{"rows", {{"type", "array"}, {"items", row}}}});
  s["properties"].erase("k");
  s["properties"].erase("t");
  s["properties"].erase("samples");
  s["required"] = {"controller", "cycle", "rows"};
  return s;
}

json status_schema() {
  return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
          {"title", "armbench.RunStatus"},
          {"type", "object"},
          {"properties",
           {{"state", {{"enum", {"idle", "running", "paused", "finished", "stopped", "failed"}}}},
            {"run_id", {{"type", "string"}}},
            {"case", {{"type", "string"}}},
            {"controllers", {{"type", "array"}, {"items", {{"type", "string"}}}}},
            {"speed", {{"type", "number"}, {"description", "simulated s per wall s requested"}}},
            {"stream_rate_hz", {{"type", "number"}, {"description", "live messages per s per controller"}}},
            {"simulated_s", {{"type", "number"}}},
            {"wall_s", {{"type", "number"}}},
            {"dropped", {{"type", "integer"}, {"description", "messages dropped for slow clients"}}},
            {"output", {{"type", "string"}}},
            {"message", {{"type", "string"}}}}},
          {"required", {"state"}}};
}

std::vector<ChannelInfo> make_channels() {
  return {
      {Channel::joint_states, "/armbench/joint_states", "armbench.JointStates",
       sample_schema("armbench.JointStates", {{"reference", joints_schema("theta_r, the reference")},
                                              {"position", joints_schema("theta_y, the measured (encoder) position")}})
           .dump()},
      {Channel::tracking_error, "/armbench/tracking_error", "armbench.TrackingError",
       sample_schema("armbench.TrackingError", {{"error", joints_schema("e = theta_r - theta_y")}}).dump()},
      {Channel::control_voltage, "/armbench/control_voltage", "armbench.ControlVoltage",
       sample_schema("armbench.ControlVoltage", {{"fuzzy", joints_schema("fuzzy part of u, V")},
                                                 {"network", joints_schema("network (compensator) part of u, V")},
                                                 {"total", joints_schema("u, the command, V")}})
           .dump()},
      {Channel::tool_pose, "/armbench/tool_pose", "armbench.ToolPose",
       sample_schema("armbench.ToolPose", {{"reference", point_schema("tool point of the reference")},
                                           {"measured", point_schema("tool point of the measured joints")}})
           .dump()},
      {Channel::cycle_metrics, "/armbench/cycle_metrics", "armbench.CycleMetrics", metrics_schema().dump()},
      {Channel::run_status, "/armbench/run_status", "armbench.RunStatus", status_schema().dump()},
  };
}

json head(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  const std::size_t k = rec.size() - 1;
  return {
      {"controller", rec.controller}, {"cycle", rec.cycle}, {"k", k}, {"samples", samples_per_cycle}, {"t", rec.t[k]}};
}

json point(const experiment::CartesianSample& p) { return {{"x", p[0]}, {"y", p[1]}, {"z", p[2]}}; }

}  // namespace

const std::vector<ChannelInfo>& channels() {
  static const std::vector<ChannelInfo> all = make_channels();
  return all;
}

bool is_channel(std::uint32_t id) { return id >= 1 && id <= kChannelCount; }

json server_info(const std::string& session_id, double max_stream_rate_hz) {
  return {{"op", "serverInfo"},
          {"name", "armbench serve"},
          {"capabilities", json::array()},
          {"metadata", {{"max_stream_rate_hz", std::to_string(max_stream_rate_hz)}, {"units", "mm (J1), deg, V, s"}}},
          {"sessionId", session_id}};
}

json advertise() {
  json list = json::array();
  for (const ChannelInfo& c : channels())
    list.push_back({{"id", static_cast<std::uint32_t>(c.id)},
                    {"topic", c.topic},
                    {"encoding", "json"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "jsonschema"}});
  return {{"op", "advertise"}, {"channels", list}};
}

json status_message(int level, const std::string& message) {
  return {{"op", "status"}, {"level", level}, {"message", message}};
}

std::string joint_states_payload(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  json j = head(rec, samples_per_cycle);
  j["reference"] = rec.reference.back();
  j["position"] = rec.measured.back();
  return j.dump();
}

std::string tracking_error_payload(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  json j = head(rec, samples_per_cycle);
  experiment::JointSample e{};
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = rec.reference.back()[i] - rec.measured.back()[i];
  j["error"] = e;
  return j.dump();
}

std::string control_voltage_payload(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  json j = head(rec, samples_per_cycle);
  j["fuzzy"] = rec.fuzzy.back();
  j["network"] = rec.network.back();
  j["total"] = rec.command.back();
  return j.dump();
}

std::string tool_pose_payload(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  json j = head(rec, samples_per_cycle);
  // Joint-space cases (Case 1) record no tool point: forward kinematics of both, as the renderer does.
  const bool recorded = !rec.tool_measured.empty();
  j["reference"] = point(recorded ? rec.tool_reference.back() : experiment::tool_point_mm(rec.reference.back()));
  j["measured"] = point(recorded ? rec.tool_measured.back() : experiment::tool_point_mm(rec.measured.back()));
  return j.dump();
}

std::string cycle_metrics_payload(const experiment::CycleRecord& rec, const std::vector<experiment::MetricsRow>& rows) {
  json list = json::array();
  for (const experiment::MetricsRow& r : rows)
    list.push_back({{"channel", r.channel},
                    {"unit", r.unit},
                    {"rms_error", r.rms_error},
                    {"max_abs_error", r.max_abs_error},
                    {"control_max_abs_V", r.control_max_abs ? json(*r.control_max_abs) : json(nullptr)}});
  return json{{"controller", rec.controller}, {"cycle", rec.cycle}, {"rows", list}}.dump();
}

std::array<std::uint8_t, 13> message_data_header(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  std::array<std::uint8_t, 13> h{};
  h[0] = 0x01;  // Message Data
  for (int i = 0; i < 4; ++i) h[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) h[5 + i] = static_cast<std::uint8_t>(timestamp_ns >> (8 * i));
  return h;
}

}  // namespace armbench::dashboard
