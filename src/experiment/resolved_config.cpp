#include "experiment/resolved_config.hpp"

#include "control/controller_schema.hpp"
#include "model/actuator_schema.hpp"
#include "plant/plant_options_schema.hpp"

namespace armbench::experiment {

namespace {

template <class Config>
nlohmann::json parameter_value(const params::Schema<Config>& schema, const params::Parameter<Config>& p,
                               const Config& config) {
  if (p.type == params::Type::Choice) return schema.get_text(config, p.spec.key);
  const std::vector<double> v = p.get(config);
  auto one = [&](double x) -> nlohmann::json {
    if (p.type == params::Type::Boolean) return x != 0.0;
    if (p.type == params::Type::Integer) return static_cast<long long>(x);
    return x;
  };
  if (p.shape == params::Shape::Scalar && v.size() == 1) return one(v[0]);
  nlohmann::json list = nlohmann::json::array();
  for (double x : v) list.push_back(one(x));
  return list;
}

template <class Config>
nlohmann::json all_parameters(const params::Schema<Config>& schema, const Config& config) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& p : schema.parameters()) j[p.spec.key] = parameter_value(schema, p, config);
  return j;
}

nlohmann::json point(const std::array<double, 3>& p) { return {p[0], p[1], p[2]}; }

nlohmann::json trajectory_json(const TrajectorySpec& t) {
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : t.corners_mm) corners.push_back(point(c));
  static constexpr const char* kKinds[] = {"joint_sine", "point_to_point", "polyline"};  // the YAML's names
  return {{"kind", kKinds[static_cast<int>(t.kind)]},
          {"centre_tool_mm", point(t.centre_tool_mm)},
          {"amplitude_mm_deg", t.amplitude},
          {"period_s", t.period_s},
          {"start_mm", point(t.start_mm)},
          {"end_mm", point(t.end_mm)},
          {"move_s", t.move_s},
          {"cartesian_line", t.cartesian_line},
          {"corners_mm", corners},
          {"closed", t.closed},
          {"segment_s", t.segment_s},
          {"hold_s", t.hold_s}};
}

}  // namespace

nlohmann::json resolved_configuration(const CaseConfig& cfg, const std::vector<ControllerRun>& selected,
                                      const model::ActuatorSet& actuators) {
  nlohmann::json runs = nlohmann::json::object();
  nlohmann::json controllers = nlohmann::json::object();
  for (const ControllerRun& r : selected) {
    runs[r.name] = {{"reported_cycle", r.cycles}, {"total_cycles", r.total_cycles()}};
    controllers[r.name] = all_parameters(control::controller_schema(), r.config);
  }
  plant::PlantOptions plant = cfg.plant;
  plant.noise_seed = cfg.seed;  // as the runner sets it
  return {{"case",
           {{"name", cfg.name},
            {"control_rate_hz", cfg.control_rate_hz},
            {"seed", cfg.seed},
            {"initial_state_from", cfg.initial_state_from},
            {"cycles", runs},
            {"trajectory", trajectory_json(cfg.trajectory)}}},
          {"controllers", controllers},
          {"plant", all_parameters(plant::plant_options_schema(), plant)},
          {"actuators", all_parameters(model::actuator_schema(), actuators)}};
}

}  // namespace armbench::experiment
