#pragma once
// The internal-health figures of a learning controller over its cycles (protocol step 3 of
// docs/readings.md): criteria about what the network and the rule tables do, never tracking errors.
//
// Inputs : per sample (add_sample): the compensator output u_R (V, the paper joints), the largest
//          Gaussian activation, mu; per cycle end (end_cycle): the network parameters (widths) and
//          the rule tables; the controller's parameters (output bound, mu_max, min_width, the
//          consequent limit).
// Outputs: HealthFigures and the pass/fail of each criterion H1-H6 (network), with the thresholds
//          fixed in docs/readings.md. Every cycle must have the same number of samples.
#include <string>
#include <vector>

#include "control/controller_params.hpp"
#include "control/fuzzy/rule_base.hpp"
#include "control/networks/network_state.hpp"

namespace armbench::experiment {

struct HealthFigures {
  bool has_network = false;
  double active_fraction = 0.0;     ///< H1: samples whose largest Gaussian > 1e-6
  double saturated_fraction = 0.0;  ///< H2: samples with |u_R| >= 0.95 U on some joint
  int widths_at_min = 0;            ///< H3: widths at min_width after the last cycle
  double min_width = 0.0;           ///< smallest width after the last cycle
  double mu_at_max_fraction = 0.0;  ///< H4: samples with mu at mu_max
  double change_first_last = 0.0;   ///< H5a: RMS of u_R(last) - u_R(first cycle), V
  double variation_last = 0.0;      ///< H5b: std / RMS of u_R over the last cycle, mean over joints
  double rms_last = 0.0;            ///< H6: RMS of u_R over the last cycle, mean over joints, V
  double mu_final = 0.0;
  double pinned_consequents = 0.0;  ///< rule-table entries at the clamp after the last cycle (fraction)
  double table_change_first = 0.0;  ///< max |table(c2) - table(c1)|
  double table_change_last = 0.0;   ///< max |table(cN) - table(cN-1)|
};

/// "pass", or the failed criteria, e.g. "fail H2 H4"; "-" without a network.
std::string network_verdict(const HealthFigures& h);
/// The rule tables' criteria S1 (pinned consequents), S2 (the table settles): "pass" or "fail S1 ...".
std::string rules_verdict(const HealthFigures& h);

class HealthRecorder {
 public:
  HealthRecorder(const control::ControllerConfig& cfg, bool has_network);

  void add_sample(const double* u_R, double activity, double mu);
  void end_cycle(const control::NetworkState& network, const std::vector<control::RuleTable>& tables);
  HealthFigures figures() const;

 private:
  void output_figures(HealthFigures& h) const;
  void table_figures(HealthFigures& h) const;

  std::size_t joints_, hidden_;
  bool network_;
  double bound_, mu_max_, min_width_, consequent_limit_;
  std::size_t samples_ = 0, active_ = 0, saturated_ = 0, mu_at_max_ = 0;
  std::vector<std::vector<double>> cycles_;  // u_R per cycle, sample-major (k * joints + j)
  std::vector<double> current_;
  std::vector<std::vector<control::RuleTable>> tables_;
  std::vector<double> widths_;
  double mu_final_ = 0.0;
};

}  // namespace armbench::experiment
