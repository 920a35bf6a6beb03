#include "experiment/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "common/schema_yaml.hpp"
#include "control/controller_factory.hpp"
#include "experiment/controller_yaml.hpp"
#include "experiment/results_format.hpp"
#include "plant/plant_options_schema.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {

fs::path existing_file(const YamlNode& parent, std::string_view key, const fs::path& base) {
  const YamlNode n = parent.at(key);
  fs::path p = n.string();
  if (p.is_relative()) p = base / p;
  p = p.lexically_normal();
  std::error_code ec;  // a path the system refuses (a name over NAME_MAX, no permission) is a ConfigError too
  if (!fs::is_regular_file(p, ec))
    throw n.error("file not found: " + p.string() + (ec ? " (" + ec.message() + ")" : ""));
  return p;
}

std::array<double, 3> point3(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != 3) throw n.error("expected a point [x, y, z] in mm");
  return {n[0].number(), n[1].number(), n[2].number()};
}

// Work limits (not physics): a case longer than this is a mistake, and would allocate without bound.
constexpr double kMaxSegmentSeconds = 600.0;   // move_s, period_s, segment_s, hold_s
constexpr double kMaxControlRateHz = 10000.0;  // the paper runs at 200 Hz
constexpr double kMaxSamplesPerCycle = 1e6;    // about 80 MB of recorded time series per cycle
constexpr double kMaxStepsPerSample = 1000.0;  // physics steps per control sample
constexpr std::size_t kMaxCorners = 1000;

double positive_time(const YamlNode& parent, std::string_view key) {
  const double v = parent.positive(key);
  if (v > kMaxSegmentSeconds)
    throw parent.at(key).error("must be at most " + std::to_string(static_cast<int>(kMaxSegmentSeconds)) + " s");
  return v;
}

double trajectory_seconds(const TrajectorySpec& s) {
  switch (s.kind) {
    case TrajectoryKind::JointSine:
      return s.period_s + s.hold_s;
    case TrajectoryKind::PointToPoint:
      return s.move_s + s.hold_s;
    case TrajectoryKind::Polyline:
      return static_cast<double>(s.corners_mm.size() - (s.closed ? 0 : 1)) * s.segment_s + s.hold_s;
  }
  return 0.0;
}

int cycle_count(const YamlNode& parent, std::string_view key, int fallback, int minimum) {
  if (!parent.has(key)) return fallback;
  const YamlNode n = parent.at(key);
  const long v = n.integer();
  if (v < minimum || v > 1000) throw n.error("must be an integer in " + std::to_string(minimum) + "..1000");
  return static_cast<int>(v);
}

TrajectorySpec load_trajectory(const YamlNode& t) {
  TrajectorySpec s;
  const std::string kind = t.string("kind");
  if (kind == "joint_sine") {
    t.only_keys({"kind", "centre_tool_mm", "amplitude", "period_s", "hold_s"});
    s.kind = TrajectoryKind::JointSine;
    s.centre_tool_mm = point3(t.at("centre_tool_mm"));
    const std::vector<double> a = t.numbers("amplitude", armbench::kNumJoints);
    std::copy(a.begin(), a.end(), s.amplitude.begin());
    s.period_s = positive_time(t, "period_s");
  } else if (kind == "point_to_point") {
    t.only_keys({"kind", "start_mm", "end_mm", "move_s", "hold_s", "interpolation"});
    s.kind = TrajectoryKind::PointToPoint;
    s.start_mm = point3(t.at("start_mm"));
    s.end_mm = point3(t.at("end_mm"));
    s.move_s = positive_time(t, "move_s");
    if (t.has("interpolation")) {
      const YamlNode i = t.at("interpolation");
      const std::string v = i.string();
      if (v == "straight_line")
        s.cartesian_line = true;
      else if (v != "joint_cubic")
        throw i.error("expected joint_cubic or straight_line");
    }
  } else if (kind == "polyline") {
    t.only_keys({"kind", "corners_mm", "closed", "segment_s", "hold_s"});
    s.kind = TrajectoryKind::Polyline;
    const YamlNode c = t.at("corners_mm");
    if (!c.is_sequence() || c.size() < 2 || c.size() > kMaxCorners)
      throw c.error("expected 2.." + std::to_string(kMaxCorners) + " corners");
    for (const YamlNode& p : c.items()) s.corners_mm.push_back(point3(p));
    s.closed = t.boolean_or("closed", true);
    s.segment_s = positive_time(t, "segment_s");
  } else {
    throw t.at("kind").error("unknown trajectory kind (joint_sine, point_to_point, polyline)");
  }
  s.hold_s = t.has("hold_s") ? t.non_negative("hold_s") : 0.0;
  if (s.hold_s > kMaxSegmentSeconds)
    throw t.at("hold_s").error("must be at most " + std::to_string(static_cast<int>(kMaxSegmentSeconds)) + " s");
  return s;
}

}  // namespace

const ControllerRun* CaseConfig::find(const std::string& controller) const {
  for (const ControllerRun& r : controllers)
    if (r.name == controller) return &r;
  return nullptr;
}

namespace {

void load_model_and_plant(const YamlNode& root, const fs::path& base, CaseConfig& c) {
  const YamlNode model = root.at("model");
  model.only_keys({"urdf", "actuators"});
  c.urdf = existing_file(model, "urdf", base);
  c.actuators = existing_file(model, "actuators", base);

  const YamlNode plant = root.at("plant");
  read_parameters(plant, plant::plant_options_schema(), c.plant);
  c.control_rate_hz = root.positive("control_rate_hz");
  if (c.control_rate_hz > kMaxControlRateHz)
    throw root.at("control_rate_hz")
        .error("must be at most " + std::to_string(static_cast<int>(kMaxControlRateHz)) + " Hz");
  // The physics step must divide the control period so the zero-order hold lasts whole steps.
  const double steps = 1.0 / (c.control_rate_hz * c.plant.physics_dt);
  if (steps > kMaxStepsPerSample)
    throw plant.at("physics_dt")
        .error("more than " + std::to_string(static_cast<int>(kMaxStepsPerSample)) +
               " physics steps per control sample (a work limit)");
  if (steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-6)
    throw plant.at("physics_dt").error("must divide the control period 1/control_rate_hz into whole steps");
}

void load_controllers(const YamlNode& root, int default_cycles, CaseConfig& c) {
  control::ControllerConfig shared;
  shared.sample_period = c.sample_period();
  if (root.has("parameters")) apply_controller_yaml(root.at("parameters"), shared);

  const YamlNode ctrls = root.at("controllers");
  if (!ctrls.is_map() || ctrls.size() == 0) throw ctrls.error("expected a mapping of controller names");
  for (const std::string& name : ctrls.keys()) {
    const YamlNode entry = ctrls.at(name);
    const auto kind = control::parse_controller_kind(name);
    if (!kind) throw entry.error("unknown controller '" + name + "' (" + control::kind_names() + ")");
    ControllerRun run;
    run.name = name;
    run.config = shared;
    run.config.kind = *kind;
    run.cycles = default_cycles;
    if (entry.is_map()) {
      entry.only_keys({"cycles", "long_run_cycles", "parameters"});
      run.cycles = cycle_count(entry, "cycles", default_cycles, 1);
      run.long_run_cycles = cycle_count(entry, "long_run_cycles", 0, 0);
      if (entry.has("parameters")) apply_controller_yaml(entry.at("parameters"), run.config);
    } else if (entry.raw().IsDefined() && !entry.raw().IsNull()) {
      throw entry.error("expected a mapping (or nothing) for the controller entry");
    }
    validate_controller_config(run.config, entry);
    c.controllers.push_back(std::move(run));
  }
}

CaseConfig read_case(const YamlNode& root, const fs::path& yaml) {
  if (!root.is_map()) throw root.error("a case file must be a mapping");
  root.only_keys({"case", "description", "model", "plant", "control_rate_hz", "seed", "trajectory", "cycles",
                  "initial_state_from", "parameters", "controllers"});
  CaseConfig c;
  c.file = yaml;
  const fs::path base = yaml.parent_path().empty() ? fs::path(".") : yaml.parent_path();
  c.name = root.string("case");
  if (c.name.empty() || c.name.size() > 64 || c.name.find_first_of(",\"\n/") != std::string::npos)
    throw root.at("case").error("must be a name of 1..64 characters without commas, quotes or slashes");
  c.description = root.string_or("description", "");
  load_model_and_plant(root, base, c);
  if (root.has("seed")) {
    const YamlNode s = root.at("seed");
    const long v = s.integer();
    if (v < 0) throw s.error("must not be negative");
    c.seed = static_cast<std::uint64_t>(v);
  }
  c.trajectory = load_trajectory(root.at("trajectory"));
  if (trajectory_seconds(c.trajectory) * c.control_rate_hz > kMaxSamplesPerCycle)
    throw root.at("trajectory")
        .error("more than " + std::to_string(static_cast<long>(kMaxSamplesPerCycle)) +
               " control samples per cycle (a work limit: duration x control_rate_hz)");
  const int default_cycles = cycle_count(root, "cycles", 1, 1);
  if (root.has("initial_state_from")) {
    c.initial_state_from = root.string("initial_state_from");
    c.initial_state_line = root.at("initial_state_from").line();
  }
  load_controllers(root, default_cycles, c);
  return c;
}

}  // namespace

CaseConfig load_case(const fs::path& yaml, const Overrides& overrides) {
  const YamlNode root = YamlNode::load_file(yaml.string());
  if (overrides.empty()) return read_case(root, yaml);
  refuse_document(overrides, OverrideDocument::Hardware,
                  "an armbench-rt hardware-configuration key (rt.yaml); only armbench-rt takes rt.*");
  const YAML::Node& tree = root.raw();  // root's nodes: apply_overrides' copy shares them, so read_case sees the edits
  if (!tree.IsMap()) throw root.error("a case file must be a mapping");
  apply_overrides(tree, overrides);
  try {
    CaseConfig c = read_case(root, yaml);
    c.overrides = overrides;
    return c;
  } catch (const ConfigError& e) {
    throw attribute_to_override(e, overrides, OverrideDocument::Case, tree);
  }
}

model::ActuatorSet load_actuators(const fs::path& yaml, const Overrides& overrides) {
  const YamlNode root = YamlNode::load_file(yaml.string());
  if (overrides.empty()) return model::read_actuators(root);
  // controllers.<name> overrides are not consulted here: the case document is not needed.
  const YAML::Node& tree = root.raw();
  const YAML::Node no_case;
  apply_overrides(tree, overrides, OverrideDocument::Actuators, no_case);
  try {
    return model::read_actuators(root);
  } catch (const ConfigError& e) {
    throw attribute_to_override(e, overrides, OverrideDocument::Actuators, no_case);
  }
}

model::ActuatorSet load_case_actuators(const CaseConfig& cfg) { return load_actuators(cfg.actuators, cfg.overrides); }

fs::path learned_state_file(const fs::path& run_dir, const std::string& controller) {
  return run_dir / learned_state_file_name(controller);
}

std::optional<fs::path> resolve_initial_state_dir(const CaseConfig& cfg, const fs::path& out) {
  if (cfg.initial_state_from.empty()) return std::nullopt;
  fs::path p = cfg.initial_state_from;
  if (p.is_relative()) {
    fs::path o = out;
    if (o.filename().empty()) o = o.parent_path();
    p = o.parent_path() / p;
  }
  return p.lexically_normal();
}

}  // namespace armbench::experiment
