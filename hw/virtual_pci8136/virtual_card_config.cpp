#include "virtual_pci8136/virtual_card_config.hpp"

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "common/strict_yaml.hpp"

#ifndef ARMBENCH_INSTALL_DATADIR
#define ARMBENCH_INSTALL_DATADIR "/usr/share/armbench"
#endif
#ifndef ARMBENCH_BINDIR_TO_DATADIR
#define ARMBENCH_BINDIR_TO_DATADIR "../share/armbench"
#endif

namespace armbench::hw {

namespace fs = std::filesystem;

const char* to_string(FaultInjection::Kind kind) {
  switch (kind) {
    case FaultInjection::Kind::LimitSwitch:
      return "limit_switch";
    case FaultInjection::Kind::Alarm:
      return "alarm";
    case FaultInjection::Kind::EncoderJump:
      return "encoder_jump";
    case FaultInjection::Kind::StuckOutput:
      return "stuck_output";
    case FaultInjection::Kind::Delay:
      return "delay";
    case FaultInjection::Kind::Stall:
      return "stall";
    case FaultInjection::Kind::Crash:
      return "crash";
  }
  return "?";
}

namespace {

// A model file not named in the config: the share directory next to the running program (an
// installed package, also one installed into a scratch root by scripts/flash --root), else the
// working directory's models/ (a build tree), else the configured install directory.
std::string default_model_file(const std::string& name) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = (exe.parent_path() / ARMBENCH_BINDIR_TO_DATADIR / "models" / name).lexically_normal();
    if (fs::exists(beside, ec)) return beside.string();
  }
  const fs::path local = fs::path("models") / name;
  if (fs::exists(local)) return local.string();
  return (fs::path(ARMBENCH_INSTALL_DATADIR) / "models" / name).string();
}

std::string resolve(const fs::path& base, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? path.string() : (base / path).lexically_normal().string();
}

int integer_in(const YamlNode& node, const char* key, long lo, long hi, long fallback) {
  if (!node.has(key)) return static_cast<int>(fallback);
  const YamlNode child = node.at(key);
  const long v = child.integer();
  if (v < lo || v > hi) throw child.error("must be in " + std::to_string(lo) + " .. " + std::to_string(hi));
  return static_cast<int>(v);
}

int crash_signal(const YamlNode& node) {
  const std::string name = node.string();
  if (name == "SEGV") return SIGSEGV;
  if (name == "ABRT") return SIGABRT;
  if (name == "FPE") return SIGFPE;
  if (name == "BUS") return SIGBUS;
  throw node.error("expected SEGV, ABRT, FPE or BUS");
}

FaultInjection parse_fault(const YamlNode& f) {
  FaultInjection out;
  const std::string kind = f.string("kind");
  out.t = f.non_negative("t");
  if (kind == "limit_switch") {
    f.only_keys({"kind", "t", "axis", "side"});
    out.kind = FaultInjection::Kind::LimitSwitch;
    out.axis = integer_in(f, "axis", 0, kCardAxes - 1, 0);
    const std::string side = f.string("side");
    if (side != "plus" && side != "minus") throw f.at("side").error("expected 'plus' or 'minus'");
    out.plus_side = side == "plus";
  } else if (kind == "alarm") {
    f.only_keys({"kind", "t"});
    out.kind = FaultInjection::Kind::Alarm;
  } else if (kind == "encoder_jump") {
    f.only_keys({"kind", "t", "axis", "counts"});
    out.kind = FaultInjection::Kind::EncoderJump;
    out.axis = integer_in(f, "axis", 0, kCardAxes - 1, 0);
    out.counts = f.integer("counts");
  } else if (kind == "stuck_output") {
    f.only_keys({"kind", "t", "channel", "volts"});
    out.kind = FaultInjection::Kind::StuckOutput;
    out.channel = integer_in(f, "channel", 0, kCardAxes - 1, 0);
    out.volts = f.number("volts");
  } else if (kind == "delay" || kind == "stall") {
    f.only_keys({"kind", "t", "seconds"});
    out.kind = kind == "delay" ? FaultInjection::Kind::Delay : FaultInjection::Kind::Stall;
    out.seconds = f.positive("seconds");
  } else if (kind == "crash") {
    f.only_keys({"kind", "t", "signal"});
    out.kind = FaultInjection::Kind::Crash;
    out.signal = crash_signal(f.at("signal"));
  } else {
    throw f.at("kind").error("expected one of limit_switch, alarm, encoder_jump, stuck_output, delay, stall, crash");
  }
  return out;
}

}  // namespace

namespace {

// The robot keys: model files (relative to the config's directory), plant options, start pose.
void read_robot_keys(const YamlNode& root, const fs::path& base, VirtualCardConfig& c) {
  c.urdf = root.has("urdf") ? resolve(base, root.string("urdf")) : default_model_file("rvm1_slide.urdf");
  c.actuators =
      root.has("actuators") ? resolve(base, root.string("actuators")) : default_model_file("rvm1_slide.actuators.yaml");
  if (root.has("physics_dt")) c.physics_dt = root.positive("physics_dt");
  if (root.has("initial_position")) {
    const std::vector<double> q = root.numbers("initial_position", kCardAxes);
    for (std::size_t i = 0; i < kCardAxes; ++i) c.initial_position[i] = q[i];
  }
  c.friction = root.boolean_or("friction", true);
  c.gravity = root.boolean_or("gravity", true);
  if (root.has("encoder_noise_counts")) c.encoder_noise_counts = root.non_negative("encoder_noise_counts");
}

// The card keys: presence, init codes, converters, switches, alarm, log and register files.
void read_card_keys(const YamlNode& root, const fs::path& base, VirtualCardConfig& c) {
  c.cards = integer_in(root, "cards", 0, 4, 1);
  c.initial_error = integer_in(root, "initial_error", 0, 27, 0);
  c.a_initial_error = integer_in(root, "a_initial_error", 0, 27, 0);
  c.p_initial_error = integer_in(root, "p_initial_error", 0, 27, 0);
  if (root.has("a_initial_delay")) c.a_initial_delay = root.non_negative("a_initial_delay");
  c.a_initial_keeps_outputs = root.boolean_or("a_initial_keeps_outputs", false);
  c.da_bits = integer_in(root, "da_bits", 8, 16, 12);
  if (root.has("origin_width")) c.origin_width = root.non_negative("origin_width");
  if (root.has("limit_margin")) c.limit_margin = root.non_negative("limit_margin");
  if (root.has("alarm_current_limit_time")) c.alarm_current_limit_time = root.non_negative("alarm_current_limit_time");
  if (root.has("write_log")) c.write_log = resolve(base, root.string("write_log"));
  if (root.has("outputs_file")) c.outputs_file = resolve(base, root.string("outputs_file"));
  c.ad_loopback = root.boolean_or("ad_loopback", true);
}

}  // namespace

VirtualCardConfig load_virtual_card_config(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path);
  if (!root.is_map()) throw root.error("expected a mapping");
  root.only_keys({"urdf",
                  "actuators",
                  "physics_dt",
                  "initial_position",
                  "friction",
                  "gravity",
                  "encoder_noise_counts",
                  "cards",
                  "initial_error",
                  "a_initial_error",
                  "p_initial_error",
                  "a_initial_delay",
                  "a_initial_keeps_outputs",
                  "da_bits",
                  "origin_width",
                  "limit_margin",
                  "alarm_current_limit_time",
                  "write_log",
                  "outputs_file",
                  "ad_loopback",
                  "faults"});
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  VirtualCardConfig c;
  read_robot_keys(root, base, c);
  read_card_keys(root, base, c);
  if (root.has("faults")) {
    for (const YamlNode& f : root.at("faults").items()) c.faults.push_back(parse_fault(f));
  }
  return c;
}

VirtualCardConfig virtual_card_config_from_environment() {
  const char* path = std::getenv("ARMBENCH_VPCI8136_CONFIG");
  if (path != nullptr && *path != '\0') return load_virtual_card_config(path);
  VirtualCardConfig c;
  c.urdf = default_model_file("rvm1_slide.urdf");
  c.actuators = default_model_file("rvm1_slide.actuators.yaml");
  return c;
}

}  // namespace armbench::hw
