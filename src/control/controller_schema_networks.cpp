// The declarations of the compensator networks' parameters (rbfn.*, hfnc.*); the rest of the
// controller schema is in controller_schema.cpp.
#include <type_traits>

#include "control/controller_schema.hpp"

namespace armbench::control::schema_parts {
namespace {

using CC = ControllerConfig;
using params::field;
using Sizes = std::vector<std::size_t>;

constexpr std::string_view kInputUnits[] = {"controller", "si"};
constexpr std::string_view kResiduals[] = {"controller", "si", "fuzzy", "fuzzy_linear"};
constexpr std::string_view kTrained[] = {"all", "weights"};
constexpr std::string_view kOutputLayers[] = {"tanh", "linear"};
static_assert(static_cast<int>(RbfnResidual::FuzzyLinear) == 3 && static_cast<int>(RbfnTrain::Weights) == 1 &&
              static_cast<int>(RbfnOutputLayer::Linear) == 1 && static_cast<int>(RbfnInputUnits::Si) == 1);

Sizes input_pairs(const CC& c) { return {1, 2, 2 * c.paper_joints}; }

// The LM damping settings the RBFN and the HFNC network share (section 3.2: mu_0, eta, bounds, retries).
template <auto Group>
void add_lm_damping(params::Schema<CC>& s, const std::string& g, std::string_view mu_source,
                    std::string_view eta_source) {
  using G = std::remove_cvref_t<decltype(std::declval<CC&>().*Group)>;
  s.add(field<CC, Group, &G::mu_initial>({.key = g + ".mu_initial",
                                          .unit = "1",
                                          .physical = params::positive(),
                                          .source = mu_source,
                                          .meaning = "LM damping mu at the start (mu_0), kept in [mu_min, mu_max]"}));
  s.add(field<CC, Group, &G::eta>(
      {.key = g + ".eta",
       .unit = "1",
       .physical = params::above(1.0),
       .source = eta_source,
       .meaning = "mu is multiplied by eta after a rejected step, divided after an accepted one"}));
  s.add(field<CC, Group, &G::mu_min>({.key = g + ".mu_min",
                                      .unit = "1",
                                      .physical = params::positive(),
                                      .source = "estimate: below 1e-6 the step is Gauss-Newton to round-off",
                                      .meaning = "lower bound of mu"}));
  s.add(field<CC, Group, &G::mu_max>({.key = g + ".mu_max",
                                      .unit = "1",
                                      .physical = params::positive(),
                                      .source = "estimate: above 1e6 the step is a negligible steepest-descent step",
                                      .meaning = "upper bound of mu"}));
  s.add(field<CC, Group, &G::max_tries>(
      {.key = g + ".max_tries",
       .unit = "tries",
       .physical = params::at_least(1),
       .work = params::closed(1, 100),
       .source = "estimate: 4 raises mu by eta^4 = 1e4 within one sample",
       .meaning = "LM steps tried per sample (mu * eta after each rejection) before the sample is skipped"}));
  s.constrain({.key = g + ".mu_initial",
               .rule = "must lie in [" + g + ".mu_min, " + g + ".mu_max]",
               .holds = [](const CC& c, std::size_t) {
                 const G& p = c.*Group;
                 return p.mu_min <= p.mu_initial && p.mu_initial <= p.mu_max;
               }});
}

// The RBFN's open readings (docs/readings.md, R6-R9), one key each.
void add_rbfn_readings(params::Schema<CC>& s) {
  s.add(field<CC, &CC::rbfn, &RbfnParams::input_units>(
      {.key = "rbfn.input_units",
       .unit = "",
       .source = "reading R6 of docs/readings.md",
       .meaning = "units of X(k) before rbfn.input_scale/offset: controller (mm, deg) or si (m, rad)",
       .choices = kInputUnits}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::residual>(
      {.key = "rbfn.residual",
       .unit = "",
       .source = "reading R7 of docs/readings.md (fuzzy: ours)",
       .meaning = "the LM residual e_j of eq. 10: controller (mm, deg), si (m, rad), fuzzy (sat(beta^1 e) on the "
                  "universe) or fuzzy_linear (beta^1 e)",
       .choices = kResiduals}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::train>(
      {.key = "rbfn.train",
       .unit = "",
       .source = "reading R8 of docs/readings.md (weights: ours)",
       .meaning = "what LM corrects: all (weights, centres, widths; eqs. 7-9) or weights (eq. 7 only)",
       .choices = kTrained}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::output_layer>(
      {.key = "rbfn.output_layer",
       .unit = "",
       .source = "reading R9 of docs/readings.md",
       .meaning = "tanh: u_R = U tanh(O / U) (the nonlinear transformation layer); linear: u_R = O",
       .choices = kOutputLayers}));
}

}  // namespace

void add_rbfn(params::Schema<CC>& s) {
  s.add(field<CC, &CC::rbfn, &RbfnParams::hidden>({.key = "rbfn.hidden",
                                                   .unit = "neurons",
                                                   .physical = params::at_least(1),
                                                   .work = params::closed(1, 10000),
                                                   .source = "paper: section 4 (40)",
                                                   .meaning = "s, the Gaussian neurons of eq. (3)"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::initial_centre>({.key = "rbfn.initial_centre",
                                                           .unit = "input units",
                                                           .source = "paper: section 4 (25)",
                                                           .meaning = "initial value of every centre component Z_i"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::initial_centre_spread>(
      {.key = "rbfn.initial_centre_spread",
       .unit = "input units",
       .physical = params::non_negative(),
       .source = "paper: 0 (identical neurons); otherwise an estimate that breaks their symmetry",
       .meaning = "deterministic spread +-spread of the initial centres"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::initial_width>({.key = "rbfn.initial_width",
                                                          .unit = "input units",
                                                          .physical = params::positive(),
                                                          .source = "paper: section 4 (20)",
                                                          .meaning = "initial width sigma_i of every neuron"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::initial_weight>({.key = "rbfn.initial_weight",
                                                           .unit = "V",
                                                           .source = "paper: section 4 (0.2)",
                                                           .meaning = "initial value of every output weight w_ij"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::input_scale>(
      {.key = "rbfn.input_scale",
       .unit = "1",
       .source = "estimate: identity (the paper maps nothing)",
       .meaning = "x_m = input_scale[m] (X_m - input_offset[m]), X = [theta_r1, e1, ..., theta_rP, eP]",
       .joints = "inputs: 1, one (reference, error) pair, or 2 x paper joints"},
      input_pairs));
  s.add(field<CC, &CC::rbfn, &RbfnParams::input_offset>(
      {.key = "rbfn.input_offset",
       .unit = "mm or deg",
       .source = "estimate: identity",
       .meaning = "offset of the input mapping (see rbfn.input_scale)",
       .joints = "inputs: 1, one (reference, error) pair, or 2 x paper joints"},
      input_pairs));
  s.add(field<CC, &CC::rbfn, &RbfnParams::output_bound>({.key = "rbfn.output_bound",
                                                         .unit = "V",
                                                         .physical = params::positive(),
                                                         .source = "estimate: 20 % of the +-10 V range",
                                                         .meaning = "U of the bounded output u_R = U tanh(O / U)"}));
  add_lm_damping<&CC::rbfn>(s, "rbfn", "paper: section 3.2 (0.01)", "paper: section 3.2 (10)");
  s.add(field<CC, &CC::rbfn, &RbfnParams::min_width>({.key = "rbfn.min_width",
                                                      .unit = "input units",
                                                      .physical = params::positive(),
                                                      .source = "estimate: keeps the widths positive",
                                                      .meaning = "widths are kept >= min_width"}));
  s.add(field<CC, &CC::rbfn, &RbfnParams::forward_gain>({.key = "rbfn.forward_gain",
                                                         .unit = "1",
                                                         .physical = params::positive(),
                                                         .source = "estimate: model-free, as M in the SOFC",
                                                         .meaning = "M in de_j/du_R,j = -M (the LM residual model)"}));
  add_rbfn_readings(s);
}

void add_hfnc(params::Schema<CC>& s) {
  s.add(field<CC, &CC::hfnc, &HfncParams::hidden>({.key = "hfnc.hidden",
                                                   .unit = "neurons",
                                                   .physical = params::at_least(1),
                                                   .work = params::closed(1, 10000),
                                                   .source = "estimate: [16] gives no size",
                                                   .meaning = "tanh hidden neurons of the coupling network"}));
  s.add(field<CC, &CC::hfnc, &HfncParams::input_scale>({.key = "hfnc.input_scale",
                                                        .unit = "1",
                                                        .physical = params::positive(),
                                                        .source = "estimate: identity",
                                                        .meaning = "multiplies e and ec before the network"}));
  s.add(
      field<CC, &CC::hfnc, &HfncParams::initial_weight_scale>({.key = "hfnc.initial_weight_scale",
                                                               .unit = "1",
                                                               .physical = params::non_negative(),
                                                               .source = "estimate: small random hidden weights",
                                                               .meaning = "hidden weights start uniform in +-scale"}));
  s.add(field<CC, &CC::hfnc, &HfncParams::seed>({.key = "hfnc.seed",
                                                 .unit = "",
                                                 .physical = params::closed(0, 9007199254740992.0),
                                                 .source = "estimate: any fixed seed (determinism)",
                                                 .meaning = "seed of the initial hidden weights"}));
  s.add(field<CC, &CC::hfnc, &HfncParams::output_bound>({.key = "hfnc.output_bound",
                                                         .unit = "V",
                                                         .physical = params::positive(),
                                                         .source = "estimate: as rbfn.output_bound",
                                                         .meaning = "U of the bounded output layer"}));
  s.add(field<CC, &CC::hfnc, &HfncParams::use_lm>({.key = "hfnc.use_lm",
                                                   .unit = "",
                                                   .source = "paper: [17] trains by LM, [16] by steepest descent",
                                                   .meaning = "LM (true) or steepest descent (false)"}));
  s.add(field<CC, &CC::hfnc, &HfncParams::learning_rate>({.key = "hfnc.learning_rate",
                                                          .unit = "1",
                                                          .physical = params::non_negative(),
                                                          .source = "estimate",
                                                          .meaning = "steepest-descent step (hfnc.use_lm false)"}));
  add_lm_damping<&CC::hfnc>(s, "hfnc", "estimate: as the RBFN (paper section 3.2)", "estimate: as the RBFN");
  s.add(field<CC, &CC::hfnc, &HfncParams::forward_gain>({.key = "hfnc.forward_gain",
                                                         .unit = "1",
                                                         .physical = params::positive(),
                                                         .source = "estimate: as the RBFN",
                                                         .meaning = "M in de/du = -M (the training residual model)"}));
}

}  // namespace armbench::control::schema_parts
