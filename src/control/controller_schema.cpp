// The declarations of every controller parameter (see controller_schema.hpp). One row per
// parameter; the default is the member initializer in controller_params.hpp. The networks' rows
// (rbfn.*, hfnc.*) are in controller_schema_networks.cpp.
#include "control/controller_schema.hpp"

#include "control/networks/lm_step.hpp"

namespace armbench::control {
namespace {

using CC = ControllerConfig;
using params::field;
using params::Spec;
using Sizes = std::vector<std::size_t>;

Sizes paper(const CC& c) { return {1, c.paper_joints}; }
Sizes every_joint(const CC& c) { return {1, c.num_joints}; }

constexpr std::string_view kFaultActions[] = {"hold_last_safe", "zero"};
static_assert(static_cast<int>(FaultAction::HoldLastSafe) == 0 && static_cast<int>(FaultAction::Zero) == 1);

constexpr std::string_view kSofcSignals[] = {"saturated", "scaled", "raw"};
static_assert(static_cast<int>(SofcSignal::Raw) == 2);

constexpr std::string_view kPaperJoints = "paper joints J1..J5";
constexpr std::string_view kAllJoints = "joints J1..J6";

void add_top_and_flc(params::Schema<CC>& s) {
  s.add(field<CC, &CC::num_joints>({.key = "num_joints",
                                    .unit = "joints",
                                    .physical = params::at_least(1),
                                    .source = "the robot: J1..J6",
                                    .meaning = "joints the controller drives",
                                    .set_by = "the robot (6)"}));
  s.add(field<CC, &CC::paper_joints>(
      {.key = "paper_joints",
       .unit = "joints",
       .physical = params::at_least(1),
       .work = params::closed(1, kMaxNetworkOutputs),
       .source = "paper: section 4 (J1..J5 under the controllers)",
       .meaning = "the first joints under the fuzzy law (and the compensator); the rest are held by the PID law"}));
  s.add(field<CC, &CC::sample_period>({.key = "sample_period",
                                       .unit = "s",
                                       .physical = params::positive(),
                                       .source = "paper: section 4 (200 Hz)",
                                       .meaning = "controller sample period T",
                                       .set_by = "the case's control_rate_hz"}));
  s.add(field<CC, &CC::flc, &FlcParams::beta_error>({.key = "flc.beta_error",
                                                     .unit = "1/mm (J1), 1/deg",
                                                     .physical = params::positive(),
                                                     .source = "paper: Table 2 (beta_i^1)",
                                                     .meaning = "scales e onto the universe: E = sat(beta^1 e)",
                                                     .joints = kPaperJoints},
                                                    paper));
  s.add(
      field<CC, &CC::flc, &FlcParams::beta_error_change>({.key = "flc.beta_error_change",
                                                          .unit = "1/mm (J1), 1/deg; per s when ec is per second",
                                                          .physical = params::positive(),
                                                          .source = "paper: Table 2 (beta_i^2)",
                                                          .meaning = "scales ec onto the universe: EC = sat(beta^2 ec)",
                                                          .joints = kPaperJoints},
                                                         paper));
  s.add(field<CC, &CC::flc, &FlcParams::beta_output>(
      {.key = "flc.beta_output",
       .unit = "V",
       .physical = params::positive(),
       .source = "paper: Table 2 (beta_i^3)",
       .meaning = "scales the defuzzified output to volts: du = beta^3 y (eq. 16)",
       .joints = kPaperJoints},
      paper));
  s.add(field<CC, &CC::flc, &FlcParams::universe_limit>(
      {.key = "flc.universe_limit",
       .unit = "1",
       .physical = params::positive(),
       .source = "estimate: Fig. 5 is not legible; a normalised universe",
       .meaning = "half width L of the universe [-L, L]; seven labels at n L / 3"}));
  s.add(field<CC, &CC::flc, &FlcParams::error_change_per_second>(
      {.key = "flc.error_change_per_second",
       .unit = "",
       .source = "estimate: false is eq. 15 read literally",
       .meaning = "ec divided by T before beta^2 (the cases' reading, experiments/README.md)"}));
}

void add_sofc(params::Schema<CC>& s) {
  s.add(field<CC, &CC::sofc, &SofcParams::gamma>({.key = "sofc.gamma",
                                                  .unit = "1",
                                                  .physical = params::non_negative(),
                                                  .source = "paper: section 4 (0.7)",
                                                  .meaning = "learning rate gamma_i of eq. (2)",
                                                  .joints = kPaperJoints},
                                                 paper));
  s.add(field<CC, &CC::sofc, &SofcParams::varsigma>(
      {.key = "sofc.varsigma",
       .unit = "1",
       .physical = params::closed(0, 1),
       .source = "paper: section 4 (0.5)",
       .meaning = "weighting distribution varsigma_i of eq. (2): (1 - varsigma) E + varsigma EC",
       .joints = kPaperJoints},
      paper));
  s.add(field<CC, &CC::sofc, &SofcParams::forward_gain>({.key = "sofc.forward_gain",
                                                         .unit = "1",
                                                         .physical = params::positive(),
                                                         .source = "paper: section 3.1 (M = 1)",
                                                         .meaning = "direct forward system gain M of eq. (2)"}));
  s.add(field<CC, &CC::sofc, &SofcParams::reward_delay>(
      {.key = "sofc.reward_delay",
       .unit = "samples",
       .physical = params::non_negative(),
       .work = params::closed(0, 1000),
       .source = "paper: eq. 2's indices give 0 (docs/readings.md, R2)",
       .meaning = "d: the rules that fired at k - d are credited with e(k), ec(k)"}));
  s.add(field<CC, &CC::sofc, &SofcParams::learning_signal>(
      {.key = "sofc.learning_signal",
       .unit = "",
       .source = "reading R3 of docs/readings.md (raw is rejected by units)",
       .meaning = "eq. 2's e, ec: beta-scaled and saturated, beta-scaled, or raw mm/deg",
       .choices = kSofcSignals}));
  s.add(field<CC, &CC::sofc, &SofcParams::consequent_limit>(
      {.key = "sofc.consequent_limit",
       .unit = "1",
       .physical = params::non_negative(),
       .source = "estimate: the output universe",
       .meaning = "|consequent| bound; 0 means flc.universe_limit"}));
}

void add_pid(params::Schema<CC>& s) {
  s.add(field<CC, &CC::pid, &PidParams::kp>({.key = "pid.kp",
                                             .unit = "V/mm (J1), V/deg",
                                             .physical = params::non_negative(),
                                             .source = "estimate: a starting point, not tuned on the plant",
                                             .meaning = "proportional gain",
                                             .joints = kAllJoints},
                                            every_joint));
  s.add(field<CC, &CC::pid, &PidParams::ki>({.key = "pid.ki",
                                             .unit = "V/(mm s) (J1), V/(deg s)",
                                             .physical = params::non_negative(),
                                             .source = "estimate: a starting point, not tuned on the plant",
                                             .meaning = "integral gain",
                                             .joints = kAllJoints},
                                            every_joint));
  s.add(field<CC, &CC::pid, &PidParams::kd>({.key = "pid.kd",
                                             .unit = "V s/mm (J1), V s/deg",
                                             .physical = params::non_negative(),
                                             .source = "estimate: a starting point, not tuned on the plant",
                                             .meaning = "derivative gain (filtered)",
                                             .joints = kAllJoints},
                                            every_joint));
  s.add(field<CC, &CC::pid, &PidParams::derivative_filter_tau>(
      {.key = "pid.derivative_filter_tau",
       .unit = "s",
       .physical = params::positive(),
       .source = "estimate: two samples",
       .meaning = "time constant of the first-order derivative filter"}));
  s.add(field<CC, &CC::pid, &PidParams::integral_limit>({.key = "pid.integral_limit",
                                                         .unit = "V",
                                                         .physical = params::non_negative(),
                                                         .source = "estimate: half the voltage range",
                                                         .meaning = "bound of the integral term |ki integral(e)|"}));
}

void add_safety(params::Schema<CC>& s) {
  s.add(field<CC, &CC::safety, &SafetyParams::voltage_min>({.key = "safety.voltage_min",
                                                            .unit = "V",
                                                            .source = "the PCI-8136 D/A range (-10 V)",
                                                            .meaning = "lower clamp of every command"}));
  s.add(field<CC, &CC::safety, &SafetyParams::voltage_max>({.key = "safety.voltage_max",
                                                            .unit = "V",
                                                            .source = "the PCI-8136 D/A range (+10 V)",
                                                            .meaning = "upper clamp of every command"}));
  s.add(field<CC, &CC::safety, &SafetyParams::max_reference_jump>(
      {.key = "safety.max_reference_jump",
       .unit = "mm (J1) or deg per sample",
       .physical = params::positive(),
       .source = "estimate: about 5x the RV-M1 joint speed limits at 200 Hz",
       .meaning = "largest accepted |theta_r(k) - theta_r(k-1)|; beyond it the sample is a fault",
       .joints = kAllJoints},
      every_joint));
  s.add(field<CC, &CC::safety, &SafetyParams::fault_action>(
      {.key = "safety.fault_action",
       .unit = "",
       .source = "estimate: holding is the gentler default",
       .meaning = "the output on a fault: the last safe command or 0 V",
       .choices = kFaultActions}));
  s.constrain({.key = "safety.voltage_max",
               .rule = "must exceed safety.voltage_min",
               .holds = [](const CC& c, std::size_t) { return c.safety.voltage_min < c.safety.voltage_max; }});
  s.constrain({.key = "paper_joints", .rule = "must not exceed num_joints", .holds = [](const CC& c, std::size_t) {
                 return c.paper_joints <= c.num_joints;
               }});
}

params::Schema<CC> build() {
  params::Schema<CC> s("controller parameters");
  add_top_and_flc(s);
  add_sofc(s);
  schema_parts::add_rbfn(s);
  add_pid(s);
  schema_parts::add_hfnc(s);
  add_safety(s);
  return s;
}

}  // namespace

const params::Schema<ControllerConfig>& controller_schema() {
  static const params::Schema<ControllerConfig> schema = build();
  return schema;
}

std::string_view group_of(std::string_view key) noexcept { return params::Schema<CC>::group_of(key); }

bool uses_group(const Preset& preset, std::string_view group) noexcept {
  if (group == "flc" || group == "paper_joints") return preset.has_fuzzy_joints();
  if (group == "sofc") return preset.learns_rule_tables();
  if (group == "rbfn") return preset.compensator == CompensatorKind::Rbfn;
  if (group == "hfnc") return preset.compensator == CompensatorKind::Coupling;
  return true;  // num_joints, sample_period, pid (it holds the joints beyond paper_joints), safety
}

}  // namespace armbench::control
