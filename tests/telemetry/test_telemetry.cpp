// The protocol side shared by armbench serve and armbench-rt --telemetry, without a network:
// which files are served (path traversal refused), the Foxglove framing and channel schemas, the
// payloads of a LiveSample, and the bind/token rule.
#include <gtest/gtest.h>

#include <array>

#include <nlohmann/json.hpp>

#include "../experiment/test_support.hpp"
#include "telemetry/exposure.hpp"
#include "telemetry/foxglove_channels.hpp"
#include "telemetry/live_payloads.hpp"
#include "telemetry/static_files.hpp"

namespace armbench::telemetry {
namespace {

namespace fs = std::filesystem;
using experiment::testing::scratch;
using experiment::testing::write_text;
using nlohmann::json;

TEST(StaticFiles, ServesFilesUnderTheRootAndNothingOutside) {
  const fs::path dir = scratch("static_files");
  write_text(dir / "root/index.html", "<html>");
  write_text(dir / "root/sub/a b.js", "x");
  write_text(dir / "root/.hidden", "secret");
  write_text(dir / "secret.txt", "outside");
  fs::create_symlink(dir / "secret.txt", dir / "root/link.txt");
  const fs::path root = dir / "root";
  EXPECT_EQ(resolve_static(root, "/"), fs::canonical(root / "index.html"));
  EXPECT_EQ(resolve_static(root, "/sub/a%20b.js"), fs::canonical(root / "sub/a b.js"));
  for (const char* bad : {"/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt",
                          "/link.txt", "/.hidden", "/sub/%00", "/sub\\..\\..\\secret.txt", "/%zz", "/%2", "secret.txt",
                          "//etc/passwd", "/nonexistent", "/sub"})
    EXPECT_EQ(resolve_static(root, bad), std::nullopt) << bad;
  EXPECT_EQ(mime_type("app.js"), "application/javascript");
}

TEST(Foxglove, MessageDataFrameIsOpcodeThenLittleEndianIdAndTimestamp) {
  const auto h = message_data_header(0x04030201u, 0x0c0b0a0908070605ull);
  const std::array<std::uint8_t, 13> expected{0x01, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_EQ(h, expected);
}

TEST(Foxglove, AdvertisesEveryChannelWithJsonEncodingAndAJsonSchema) {
  const json a = advertise();
  EXPECT_EQ(a["op"], "advertise");
  ASSERT_EQ(a["channels"].size(), kChannelCount);
  for (const json& c : a["channels"]) {
    EXPECT_EQ(c["encoding"], "json");
    EXPECT_EQ(c["schemaEncoding"], "jsonschema");
    const json schema = json::parse(c["schema"].get<std::string>());
    EXPECT_EQ(schema["type"], "object");
    EXPECT_TRUE(is_channel(c["id"].get<std::uint32_t>()));
  }
  EXPECT_FALSE(is_channel(0));
  EXPECT_FALSE(is_channel(kChannelCount + 1));
}

TEST(Foxglove, PayloadsCarryEveryRequiredFieldOfTheirSchema) {
  LiveSample s;
  s.set_controller("sofc");
  s.cycle = 2;
  s.k = 1;
  s.samples = 10;
  s.t = 0.005;
  s.reference = {1, 2, 3, 4, 5, 6};
  s.position = s.fuzzy = s.network = s.total = {1, 1, 1, 1, 1, 1};
  s.has_tool = true;
  const std::vector<std::pair<Channel, std::string>> payloads = {
      {Channel::joint_states, joint_states_payload(s)},
      {Channel::tracking_error, tracking_error_payload(s)},
      {Channel::control_voltage, control_voltage_payload(s)},
      {Channel::tool_pose, tool_pose_payload(s)},
      {Channel::cycle_metrics,
       cycle_metrics_payload("sofc", 2, std::vector<CycleMetric>{{"J1", "mm", 0.5, 1.0, 2.0}, {"X", "mm", 1, 2, {}}})}};
  for (const auto& [channel, text] : payloads) {
    const json schema = json::parse(channels()[static_cast<std::size_t>(channel) - 1].schema);
    const json payload = json::parse(text);
    for (const json& field : schema["required"]) EXPECT_TRUE(payload.contains(field.get<std::string>())) << text;
    EXPECT_EQ(payload["controller"], "sofc");
    EXPECT_EQ(payload["cycle"], 2);
  }
  const json e = json::parse(tracking_error_payload(s));
  EXPECT_EQ(e["k"], 1);
  EXPECT_EQ(e["samples"], 10);
  EXPECT_EQ(e["error"][5], 5.0);  // e = theta_r - theta_y
  const json m = json::parse(payloads.back().second);
  EXPECT_EQ(m["rows"][0]["control_max_abs_V"], 2.0);
  EXPECT_TRUE(m["rows"][1]["control_max_abs_V"].is_null());
}

TEST(LiveSample, ControllerNameIsCutToItsFixedSizeAndStaysTerminated) {
  LiveSample s;
  s.set_controller("a-name-longer-than-fifteen-characters");
  EXPECT_EQ(s.controller_name(), "a-name-longer-t");
  s.set_controller("pid");
  EXPECT_EQ(s.controller_name(), "pid");
}

TEST(Exposure, LoopbackIsFreeAnyOtherBindNeedsALongEnoughToken) {
  EXPECT_EQ(exposure_error("127.0.0.1", ""), "");
  EXPECT_EQ(exposure_error("::1", ""), "");
  EXPECT_NE(exposure_error("0.0.0.0", "").find("--token"), std::string::npos);
  EXPECT_NE(exposure_error("0.0.0.0", "short").find("16"), std::string::npos);
  EXPECT_EQ(exposure_error("0.0.0.0", "0123456789abcdef"), "");
  EXPECT_NE(exposure_error("not-an-address", "").find("not an IP address"), std::string::npos);
}

}  // namespace
}  // namespace armbench::telemetry
