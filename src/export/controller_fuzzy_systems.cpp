#include "export/controller_fuzzy_systems.hpp"

#include <sstream>
#include <stdexcept>

#include "control/controller_kinds.hpp"

namespace armbench::exporting {
namespace {

/// A per-joint list's value for joint j (a list of size 1 is broadcast, controller_params.hpp).
double joint_value(const std::vector<double>& v, std::size_t j) { return v.size() == 1 ? v[0] : v.at(j); }

/// The 49 numbers after "rule_table_J<joint>" and its count, row by row.
control::RuleTable learned_table(const std::string& text, std::size_t joint) {
  const std::string tag = "rule_table_J" + std::to_string(joint + 1);
  std::istringstream in(text);
  std::string token;
  while (in >> token && token != tag) {}
  std::size_t count = 0;
  if (!in || !(in >> count) || count != 49)
    throw std::runtime_error("learned state: no section " + tag + " of 49 values");
  control::RuleTable t{};
  for (auto& row : t)
    for (double& v : row)
      if (!(in >> v)) throw std::runtime_error("learned state: section " + tag + " holds fewer than 49 numbers");
  return t;
}

}  // namespace

std::vector<FuzzyJointSystem> controller_fuzzy_systems(const control::ControllerConfig& cfg, const std::string& name,
                                                       const std::string& learned_state_text) {
  const control::Preset& preset = control::preset_of(cfg.kind);
  std::vector<FuzzyJointSystem> systems;
  if (!preset.has_fuzzy_joints()) return systems;
  const double L = cfg.flc.universe_limit;
  for (std::size_t j = 0; j < cfg.paper_joints; ++j) {
    FuzzyJointSystem s;
    s.name = name + "_J" + std::to_string(j + 1);
    s.universe_limit = L;
    s.table = preset.learns_rule_tables() ? learned_table(learned_state_text, j) : control::state_evaluation_table(L);
    s.output_limit = preset.learns_rule_tables() && cfg.sofc.consequent_limit > 0 ? cfg.sofc.consequent_limit : L;
    s.gains = {joint_value(cfg.flc.beta_error, j), joint_value(cfg.flc.beta_error_change, j),
               joint_value(cfg.flc.beta_output, j)};
    systems.push_back(std::move(s));
  }
  return systems;
}

}  // namespace armbench::exporting
