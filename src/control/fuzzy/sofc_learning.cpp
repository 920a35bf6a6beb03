#include "control/fuzzy/sofc_learning.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace armbench::control {

SofcLearning::SofcLearning(std::vector<SofcGains> gains, double forward_gain, double consequent_limit,
                           std::size_t reward_delay, SofcSignal signal)
    : gains_(std::move(gains)),
      forward_gain_(forward_gain),
      consequent_limit_(consequent_limit),
      delay_(reward_delay),
      signal_(signal) {
  for (const SofcGains& g : gains_) rates_.push_back(g.gamma / forward_gain_);  // eq. 2: gamma / M
}

void SofcLearning::learn(std::size_t joint, const FuzzyStep& step, std::size_t sample, std::span<RuleFiring> history,
                         RuleTable& table) const noexcept {
  const RuleFiring& now = step.firing;
  // eq. 2's e(k), ec(k) in the chosen reading (docs/readings.md, R3).
  double E = step.E, EC = step.EC;
  if (signal_ == SofcSignal::Scaled) {
    E = step.E_linear;
    EC = step.EC_linear;
  } else if (signal_ == SofcSignal::Raw) {
    E = step.e;
    EC = step.ec;
  }
  // Reward delay d: the ring holds the firings of the last d + 1 samples; the firing of k - d is
  // credited with the performance E(k), EC(k).
  const std::size_t stride = gains_.size();  // one entry per joint and sample
  const std::size_t slot = delay_ == 0 ? 0 : sample % (delay_ + 1);
  history[slot * stride + joint] = now;
  if (sample < delay_) return;  // nothing fired d samples ago yet in this cycle
  const std::size_t old = delay_ == 0 ? 0 : (sample - delay_) % (delay_ + 1);
  modify_rules(joint, history[old * stride + joint], E, EC, table);
}

void SofcLearning::modify_rules(std::size_t joint, const RuleFiring& f, double E, double EC,
                                RuleTable& t) const noexcept {
  const SofcGains& g = gains_[joint];
  const double signal = (1.0 - g.varsigma) * E + g.varsigma * EC;  // eq. 2: (1 - varsigma) e + varsigma ec
  const double rate = rates_[joint];                               // eq. 2: gamma / M
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double s = f.strength(a, b);  // eq. 2: w_e^l w_ec^l of rule l
      if (s == 0.0) continue;
      const double v = t[f.ie + a][f.iec + b] + s * rate * signal;  // eq. 2: u^l(k+1) = u^l(k) + ...
      if (std::isfinite(v)) t[f.ie + a][f.iec + b] = std::clamp(v, -consequent_limit_, consequent_limit_);
    }
}

}  // namespace armbench::control
