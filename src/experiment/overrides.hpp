#pragma once
// `--set KEY=VALUE`: overriding any parameter a run reads (the case file's keys, every controller
// parameter of control/controller_schema, every plant option and actuator parameter), for every
// front end: armbench's commands, the sweep runner, a dashboard, a Python module.
//
//   Overrides o = parse_overrides({"controllers.sofc.gamma=3", "plant.actuators.J1.motor.kt=0.04"});
//   CaseConfig cfg = load_case("experiments/case1.yaml", o);    // case_config.hpp: validated as the file
//   model::ActuatorSet a = load_case_actuators(cfg);            // the actuator file with its overrides
//   RunOptions opt; opt.overrides = o; run_case(path, opt);      // case_runner.hpp: a whole run
//   apply_overrides(tree, o, OverrideDocument::Case);            // the YAML level underneath
//
// Meaning: an override is an edit of the YAML document before it is read: KEY names the place,
// VALUE (YAML: 3, 1e-3, true, zero, [1, 2, 3]) replaces what the file holds there or is added
// (missing mappings on the way are created). The document is then read by the file's own loader,
// so every check is the file's: unknown key, type, schema bound, cross-field rule, work limit.
// A case-wide key (parameters.sofc.gamma) therefore does not replace a controller's own value.
// Keys (first match wins):
//   plant.actuators.J<n>.<key>   the actuator file's actuators.J<n>.<key> (model/actuator_schema.hpp),
//                                e.g. plant.actuators.J3.motor.kt (the keys of `armbench identify`)
//   rt.<key>                     armbench-rt's hardware configuration (hw/src/hw_config.hpp), e.g.
//                                rt.start_tolerance, rt.axes[2].max_tracking_error; only armbench-rt
//                                reads it (load_case refuses rt.* keys)
//   controllers.<name>.<key>     controller <name> of the case (it must be there): cycles,
//                                long_run_cycles, parameters.<k>, or a controller-schema key <k>
//                                (= parameters.<k>); a key of the controller's own group may omit
//                                the group: controllers.sofc.gamma = controllers.sofc.parameters.sofc.gamma
//   anything else                the case file's key as written: seed, cycles, control_rate_hz,
//                                plant.friction, parameters.sofc.gamma (every controller),
//                                trajectory.period_s, model.actuators (relative to the case file)
//   KEY[i]                       element i (0-based) of a list the document holds at KEY, also on
//                                the way: rt.axes[2].max_speed (the list must be in the file)
// Errors: malformed text (no '=', empty key or value): UsageError (exit 1). A key or value the
//         loader rejects: ConfigError with file "--set", the key, the value and the loader's own
//         problem ("--set: field 'controllers.sofc.gamma' = '-1': must be in (0, inf)"); an error
//         the loader reports elsewhere (a rule across fields) keeps its place and names the overrides.
// Standard library, yaml-cpp and the schemas only; no files are read or written here.
#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>
#include <vector>

#include "common/config_error.hpp"
#include "common/parameter_spec.hpp"

namespace armbench::experiment {

struct Override {
  std::string key;    ///< as given: "controllers.sofc.gamma", "plant.actuators.J1.motor.kt", "seed"
  std::string value;  ///< YAML text: "3", "[1, 2, 3]", "true"
  bool operator==(const Override&) const = default;
};
using Overrides = std::vector<Override>;

/// "KEY=VALUE" (split at the first '='); UsageError when malformed.
Override parse_override(std::string_view text);
Overrides parse_overrides(const std::vector<std::string>& texts);
/// "KEY=VALUE" again (the manifest's "overrides" list, a sweep point's label).
std::string override_text(const Override& o);
std::vector<std::string> override_texts(const Overrides& o);

/// Which YAML document an override edits: the case file, the actuator file (plant.actuators.*) or
/// armbench-rt's hardware configuration rt.yaml (rt.*).
enum class OverrideDocument { Case, Actuators, Hardware };
OverrideDocument document_of(const Override& o);
/// ConfigError naming the first override of `document` with `problem` (a command that reads no such document).
void refuse_document(const Overrides& overrides, OverrideDocument document, const std::string& problem);

/// The schema declaration behind a key (bounds, type), or nullptr for a case key outside the schemas
/// (seed, trajectory.*) or a key no schema declares. `parameters.<k>` and `controllers.<n>.<k>`:
/// the controller schema; `plant.actuators.J<n>.<k>`: the actuator schema; `plant.<k>`: the plant's.
struct OverrideParameter {
  const params::Spec* spec = nullptr;
  params::Type type = params::Type::Real;
};
OverrideParameter override_parameter(const std::string& key);

/// Sets the overrides of `document` in `tree` (the root of that document; YAML::Node is a handle
/// that shares its node, so the edit made through a copy of it reaches the caller's tree), in order. `case_tree` is the
/// case document, consulted for the controller names (equal to `tree` for the case document). ConfigError naming the
/// override when a place cannot hold the value (a scalar on the way, no list at KEY[i], a controller not in the case, a
/// VALUE that is not YAML).
void apply_overrides(const YAML::Node& tree, const Overrides& overrides, OverrideDocument document,
                     const YAML::Node& case_tree);
/// The overrides of the case document itself.
inline void apply_overrides(const YAML::Node& case_tree, const Overrides& overrides) {
  apply_overrides(case_tree, overrides, OverrideDocument::Case, case_tree);
}

/// The loader's error `e` on a document edited by `overrides`: named by the override whose place
/// it concerns ("--set", key, value, problem), otherwise `e` with the overrides appended.
ConfigError attribute_to_override(const ConfigError& e, const Overrides& overrides, OverrideDocument document,
                                  const YAML::Node& case_tree);

}  // namespace armbench::experiment
