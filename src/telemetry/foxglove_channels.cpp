#include "telemetry/foxglove_channels.hpp"

#include <array>

#include "common/robot_layout.hpp"

namespace armbench::telemetry {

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
           {{"state", {{"enum", {"idle", "running", "paused", "finished", "stopped", "tripped", "failed"}}}},
            {"run_id", {{"type", "string"}}},
            {"case", {{"type", "string"}}},
            {"controllers", {{"type", "array"}, {"items", {{"type", "string"}}}}},
            {"speed", {{"type", "number"}, {"description", "simulated s per wall s requested"}}},
            {"stream_rate_hz", {{"type", "number"}, {"description", "live messages per s per controller"}}},
            {"simulated_s", {{"type", "number"}}},
            {"wall_s", {{"type", "number"}}},
            {"dropped", {{"type", "integer"}, {"description", "messages dropped for slow clients"}}},
            {"output", {{"type", "string"}}},
            {"execution_max_us", {{"type", "number"}, {"description", "armbench-rt: longest cycle so far"}}},
            {"overruns", {{"type", "integer"}, {"description", "armbench-rt: cycles past their deadline"}}},
            {"ring_dropped", {{"type", "integer"}, {"description", "armbench-rt: samples the full ring dropped"}}},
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

}  // namespace

const std::vector<ChannelInfo>& channels() {
  static const std::vector<ChannelInfo> all = make_channels();
  return all;
}

bool is_channel(std::uint32_t id) { return id >= 1 && id <= kChannelCount; }

json server_info(const std::string& name, const std::string& session_id, double max_stream_rate_hz) {
  return {{"op", "serverInfo"},
          {"name", name},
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

std::array<std::uint8_t, 13> message_data_header(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  std::array<std::uint8_t, 13> h{};
  h[0] = 0x01;  // Message Data
  for (int i = 0; i < 4; ++i) h[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) h[5 + i] = static_cast<std::uint8_t>(timestamp_ns >> (8 * i));
  return h;
}

}  // namespace armbench::telemetry
