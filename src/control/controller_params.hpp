#pragma once
// Plain parameter structs of every controller of armbench, and the ControllerConfig the
// experiment layer fills from YAML and passes to make_controller() (controller_factory.hpp).
//
// Inputs : nothing at run time; these are values. The member initializers are the defaults: the
//          paper's values where the paper gives one (Table 2, section 4) and documented estimates
//          otherwise. Each field's key, unit, bounds, source and meaning are declared once in
//          controller_schema.cpp (the reference: docs/parameters.md).
// Outputs: none.
//
// Indexing convention: per-joint vectors are indexed by the 0-based controlled joint
// (0 = J1 slide, 1 = J2 waist, ...). Vectors of the paper controllers (FLC, SOFC) hold
// `paper_joints` entries (J1..J5); PID vectors hold `num_joints` entries (J1..J6), because the
// paper controllers hold the remaining joints (J6) with the PID of the same index.
// A vector of size 1 is broadcast to every joint it applies to. Units: mm for J1, degrees for
// J2..J6, volts, seconds.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "control/controller_kinds.hpp"

namespace armbench::control {

/// Fuzzy logic controller (section 3.3, Fig. 5, Table 2). The inputs e (eq. 14) and ec (eq. 15)
/// are multiplied by beta^1 and beta^2 onto the normalised universe [-universe_limit,
/// +universe_limit] and saturated there; seven evenly spaced triangular labels NB..PB cover it
/// (label n at n * universe_limit / 3, n = -3..3). The defuzzified output (same universe) is
/// multiplied by beta^3 to give du in volts (eq. 16).
struct FlcParams {
  std::vector<double> beta_error = {100.0, 10.0, 50.0, 10.0, 10.0};   ///< beta_i^1, 1/mm or 1/deg
  std::vector<double> beta_error_change = {1.0, 0.5, 0.8, 2.0, 2.0};  ///< beta_i^2, 1/mm or 1/deg
  std::vector<double> beta_output = {0.5, 0.5, 0.5, 0.3, 1.0};        ///< beta_i^3, V per unit
  double universe_limit = 1.0;  ///< half width of the normalised universe (estimate: Fig. 5 is not legible)
  /// false (default, eq. 15 literally): ec = e(k) - e(k-1) per sample. true: ec is divided by
  /// the sample period (mm/s, deg/s) before beta^2 — an alternative reading, see README.
  bool error_change_per_second = false;
};

/// Self-organizing rule modification, eq. (2). The learning signal uses the scaled and
/// saturated inputs (the values the FLC sees); consequents live on the output universe and are
/// clamped to +-consequent_limit.
/// R3 of docs/readings.md: what eq. (2)'s e(k), ec(k) are. Saturated: beta^1 e, beta^2 ec' on the
/// universe (what the membership functions see); Scaled: the same, not saturated; Raw: e, ec' in
/// mm or deg (per second when the error change is read so).
enum class SofcSignal : std::uint8_t { Saturated, Scaled, Raw };

struct SofcParams {
  std::vector<double> gamma = {0.7};     ///< learning rate gamma_i (paper: 0.7 for i = 1..5)
  std::vector<double> varsigma = {0.5};  ///< weighting distribution varsigma_i (paper: 0.5)
  double forward_gain = 1.0;             ///< M, the direct forward system gain (paper: 1)
  std::size_t reward_delay = 0;          ///< d: the rules that fired at k-d are credited with e(k), ec(k)
  double consequent_limit = 0.0;         ///< |consequent| bound, output-universe units; 0 = flc.universe_limit
  SofcSignal learning_signal = SofcSignal::Saturated;  ///< eq. 2's e, ec (docs/readings.md, R3)
};

/// R6 of docs/readings.md: the units X(k) is taken in before input_scale / input_offset.
enum class RbfnInputUnits : std::uint8_t { Controller, Si };
/// R7: the LM residual e_j of eq. (10): mm/deg, m/rad, or the fuzzy error E = sat(beta^1 e) on the
/// universe as the fuzzy law sees it (ours), or beta^1 e not saturated (ours).
enum class RbfnResidual : std::uint8_t { Controller, Si, Fuzzy, FuzzyLinear };
/// R8: the parameters LM corrects: weights, centres and widths (eqs. 7-9), or only the weights.
enum class RbfnTrain : std::uint8_t { All, Weights };
/// R9: u_R = U tanh(O / U) (the nonlinear transformation layer) or u_R = O (linear neurons).
enum class RbfnOutputLayer : std::uint8_t { Tanh, Linear };

/// Radial basis function network (eq. 3) trained online by Levenberg-Marquardt (eqs. 5-13).
/// Inputs X(k) = [theta_r1, e1, ..., theta_rP, eP] (mm/deg), mapped per input as
/// x_m = input_scale[m] * (X_m - input_offset[m]) before the Gaussians. Output layer bounded:
/// u_R,j = output_bound * tanh(O_j / output_bound).
struct RbfnParams {
  std::size_t hidden = 40;                  ///< s, number of Gaussian neurons (paper: 40)
  double initial_centre = 25.0;             ///< Z_i initial value, every component (paper: 25)
  double initial_centre_spread = 0.0;       ///< optional deterministic spread +-spread around initial_centre (paper: 0)
  double initial_width = 20.0;              ///< sigma_i initial value (paper: 20)
  double initial_weight = 0.2;              ///< w_ij initial value (paper: 0.2)
  std::vector<double> input_scale = {1.0};  ///< size 2*paper_joints, 2 (per (theta_r, e) pair) or 1
  std::vector<double> input_offset = {0.0};  ///< same sizes; identity mapping by default
  double output_bound = 2.0;                 ///< V; |u_R| < output_bound (estimate: 20 % of the +-10 V range)
  double mu_initial = 0.01;                  ///< mu_0 (paper: 0.01)
  double eta = 10.0;                         ///< mu multiplied / divided by eta (paper: 10)
  double mu_min = 1e-6;                      ///< lower damping bound (estimate)
  double mu_max = 1e6;                       ///< upper damping bound (estimate)
  std::size_t max_tries = 4;                 ///< LM retries with mu * eta per sample before giving up the step
  double min_width = 1e-3;                   ///< widths are kept >= min_width (positive)
  double forward_gain = 1.0;                 ///< de_j/du_R,j = -forward_gain (model-free, as M in the SOFC)
  RbfnInputUnits input_units = RbfnInputUnits::Controller;  ///< R6 (docs/readings.md)
  RbfnResidual residual = RbfnResidual::Controller;         ///< R7
  RbfnTrain train = RbfnTrain::All;                         ///< R8
  RbfnOutputLayer output_layer = RbfnOutputLayer::Tanh;     ///< R9
};

/// Independent-joint PID, u = kp e + ki integral(e) + kd de/dt (filtered), with anti-windup
/// (integration stops while the output saturates in the direction of the error, and the
/// integral term is bounded by integral_limit volts). Gains are estimates, see README.
struct PidParams {
  std::vector<double> kp = {2.0, 2.0, 2.0, 2.0, 2.0, 2.0};        ///< V/mm (J1), V/deg (J2..J6)
  std::vector<double> ki = {4.0, 4.0, 4.0, 4.0, 4.0, 4.0};        ///< V/(mm s), V/(deg s)
  std::vector<double> kd = {0.02, 0.02, 0.02, 0.02, 0.02, 0.02};  ///< V s/mm, V s/deg
  double derivative_filter_tau = 0.01;                            ///< s, first-order filter on the derivative term
  double integral_limit = 5.0;                                    ///< V, |ki * integral| bound
};

/// HFNC: our reading of Huang & Lian [16] as the paper describes it: the fixed FLC on each
/// joint plus a coupling BP network (one tanh hidden layer) whose inputs are e_i and ec_i of
/// the paper joints and whose outputs add to the FLC command; trained online per sample by LM
/// (the modified HFNC of Lin & Lian [17]) or by steepest descent (use_lm = false, as in [16]).
struct HfncParams {
  std::size_t hidden = 20;            ///< tanh hidden neurons (estimate)
  double input_scale = 1.0;           ///< multiplies e and ec before the network
  double initial_weight_scale = 0.1;  ///< initial weights uniform in +-scale from a fixed seed
  std::uint64_t seed = 1;             ///< seed of the deterministic weight initialisation
  double output_bound = 2.0;          ///< V; bounded output layer as in the RBFN
  bool use_lm = true;                 ///< LM (as [17]) or steepest descent (as [16])
  double learning_rate = 0.01;        ///< steepest-descent step (use_lm = false)
  double mu_initial = 0.01;
  double eta = 10.0;
  double mu_min = 1e-6;
  double mu_max = 1e6;
  std::size_t max_tries = 4;
  double forward_gain = 1.0;
};

enum class FaultAction : std::uint8_t {
  HoldLastSafe,  ///< output the last command computed from valid inputs
  Zero,          ///< output 0 V on every joint
};

/// Safety inside the core: input validation and output clamping.
struct SafetyParams {
  double voltage_min = -10.0;  ///< V (PCI-8136 D/A range)
  double voltage_max = 10.0;   ///< V
  /// Largest accepted |theta_r(k) - theta_r(k-1)| per joint, mm or deg per sample. Size
  /// num_joints or 1. Default: about 5x the RV-M1 joint speed limits at 200 Hz (estimate).
  std::vector<double> max_reference_jump = {10.0, 5.0, 5.0, 5.0, 5.0, 5.0};
  FaultAction fault_action = FaultAction::HoldLastSafe;
};

/// Everything make_controller() needs. The struct for the chosen kind is used; the others are
/// ignored (PID always, because it holds the joints beyond paper_joints).
struct ControllerConfig {
  ControllerKind kind = ControllerKind::Sfrbfnc;
  std::size_t num_joints = 6;    ///< joints controlled (the robot: 6)
  std::size_t paper_joints = 5;  ///< first joints under the paper controller (J1..J5); rest PID
  double sample_period = 0.005;  ///< s (200 Hz, paper section 4); used by the PID
  FlcParams flc;
  SofcParams sofc;
  RbfnParams rbfn;
  PidParams pid;
  HfncParams hfnc;
  SafetyParams safety;
};

}  // namespace armbench::control
