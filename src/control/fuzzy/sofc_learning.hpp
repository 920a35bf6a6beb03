#pragma once
// The SOFC: self-organizing rule learning of the fuzzy law (paper section 3.1, eq. 2), with a
// reward delay d (Procyk-Mamdani credit assignment).
//
// Inputs (learn, per sample k and joint i, after the fuzzy law computed du_i(k)):
//   step     the fuzzy law's step of k: the rules that fired, and e(k), ec(k) in the reading of
//            SofcParams::learning_signal (docs/readings.md, R3; default: scaled and saturated)
//   sample   how many samples this cycle accepted before k (the history below is per cycle)
//   history  the firing ring of the cycle, (d + 1) x joints entries (CycleState)
// Output: the joint's rule table, modified for the rules that fired at k - d:
//   u^l <- sat(u^l + w_e^l w_ec^l (gamma / M) [(1 - varsigma) e + varsigma ec])         (eq. 2)
//   saturated to +-consequent_limit; a non-finite candidate leaves the consequent unchanged.
//   d = 0 is the paper's form (the rules that fire now are credited). The modified table applies
//   from k + 1, because the inference of k already happened.
// Immutable after construction; the table is learned state, the ring per-cycle state.
#include <cstddef>
#include <span>
#include <vector>

#include "control/controller_params.hpp"
#include "control/fuzzy/fuzzy_law.hpp"
#include "control/fuzzy/rule_base.hpp"

namespace armbench::control {

/// eq. (2)'s coefficients of one joint: learning rate gamma and weighting distribution varsigma.
struct SofcGains {
  double gamma = 0.7;
  double varsigma = 0.5;
};

class SofcLearning {
 public:
  /// One SofcGains per joint; M = forward_gain > 0; consequent_limit > 0; reward delay d >= 0.
  SofcLearning(std::vector<SofcGains> gains, double forward_gain, double consequent_limit, std::size_t reward_delay,
               SofcSignal signal = SofcSignal::Saturated);

  /// Entries of the firing history ring a cycle needs: d + 1 samples of every joint.
  std::size_t history_size() const noexcept { return (delay_ + 1) * gains_.size(); }
  /// The bound every learned consequent is kept within: |u^l| <= consequent_limit().
  double consequent_limit() const noexcept { return consequent_limit_; }

  void learn(std::size_t joint, const FuzzyStep& step, std::size_t sample, std::span<RuleFiring> history,
             RuleTable& table) const noexcept;

 private:
  void modify_rules(std::size_t joint, const RuleFiring& credited, double E, double EC, RuleTable& t) const noexcept;

  std::vector<SofcGains> gains_;
  std::vector<double> rates_;  // gamma / M per joint (eq. 2), formed once
  double forward_gain_, consequent_limit_;
  std::size_t delay_;
  SofcSignal signal_;
};

}  // namespace armbench::control
