#pragma once
// The channels armbench serve and armbench-rt --telemetry publish in the Foxglove WebSocket
// protocol v1 (subprotocol "foxglove.websocket.v1"; spec: github.com/foxglove/ws-protocol,
// docs/spec.md), JSON message encoding, one JSON Schema per channel, and the protocol's framing.
// The payloads themselves: live_payloads.hpp.
//
// Inputs : the server's name and session id, a subscription id and a timestamp (ns).
// Outputs: the serverInfo and advertise messages (JSON) and the binary Message Data frame header:
//          opcode 0x01, uint32 subscription id, uint64 timestamp (ns), both little-endian, then
//          the payload.
// Units  : controller units at the boundary (mm for J1, degrees for J2..J6), volts, seconds; tool
//          point in mm. Every payload names its controller and cycle (several run side by side).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace armbench::telemetry {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

/// Channel ids as advertised (stable: the same id always means the same topic and schema).
enum class Channel : std::uint32_t {
  joint_states = 1,     ///< /armbench/joint_states: reference and measured J1..J6
  tracking_error = 2,   ///< /armbench/tracking_error: e = theta_r - theta_y, J1..J6
  control_voltage = 3,  ///< /armbench/control_voltage: fuzzy, network and total u, J1..J6 (Figs. 7-9(b))
  tool_pose = 4,        ///< /armbench/tool_pose: tool point, reference and measured (Fig. 10(b))
  cycle_metrics = 5,    ///< /armbench/cycle_metrics: per-cycle RMS / max per channel
  run_status = 6,       ///< /armbench/run_status: state, speed, stream rate, drops, output directory
};
inline constexpr std::uint32_t kChannelCount = 6;

struct ChannelInfo {
  Channel id;
  std::string_view topic, schema_name;
  std::string schema;  ///< JSON Schema (draft 2020-12), as text
};
const std::vector<ChannelInfo>& channels();
bool is_channel(std::uint32_t id);

/// `name`: what the server calls itself ("armbench serve", "armbench-rt").
nlohmann::json server_info(const std::string& name, const std::string& session_id, double max_stream_rate_hz);
nlohmann::json advertise();
nlohmann::json status_message(int level, const std::string& message);  ///< 0 info, 1 warning, 2 error

/// The 13-byte header of a Message Data frame (the payload follows it).
std::array<std::uint8_t, 13> message_data_header(std::uint32_t subscription_id, std::uint64_t timestamp_ns);

}  // namespace armbench::telemetry
