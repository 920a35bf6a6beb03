#pragma once
// The incremental fuzzy law of one joint (paper section 3.3, eqs. 14-16, Fig. 5): the FLC, and
// the inference half of the SOFC (its rule learning is sofc_learning.hpp).
//
// Inputs (step, per sample k):
//   table   the joint's rule table (FLC: fixed; SOFC: learned)
//   e       e(k) = theta_r(k) - theta_y(k), mm or deg                                  (eq. 14)
//   ec      ec(k) = e(k) - e(k-1) per sample, 0 on the first sample of a cycle         (eq. 15)
//   u_prev  u(k-1), the law's previous output (V), 0 at the start of a cycle
// Output (FuzzyStep):
//   E, EC   the scaled, saturated inputs beta^1 e and beta^2 ec' on [-L, L], where ec' = ec, or
//           ec / T when the error change is read per second (FlcParams::error_change_per_second);
//           also unsaturated (E_linear, EC_linear) and unscaled (e, ec'), for the SOFC's signal
//   firing  the (at most four) rules that fired for (E, EC)
//   u       u(k) = u(k-1) + beta^3 defuzzify(table, firing), kept in the voltage range (eq. 16)
// Immutable after construction; the caller keeps u(k-1) and e(k-1) (CycleState). step() is
// inline: it runs for every fuzzy joint at every sample.
#include <algorithm>

#include "control/fuzzy/rule_base.hpp"

namespace armbench::control {

/// Table 2's scaling factors of one joint: beta^1 (1/mm or 1/deg), beta^2 (1/mm or 1/deg, per
/// sample or per second), beta^3 (V per output-universe unit).
struct FuzzyGains {
  double beta_error = 1.0;
  double beta_error_change = 1.0;
  double beta_output = 1.0;
};

struct FuzzyStep {
  double E = 0.0;         ///< beta^1 e, saturated
  double EC = 0.0;        ///< beta^2 ec', saturated
  double E_linear = 0.0;  ///< beta^1 e, not saturated (a learning-signal reading, R3)
  double EC_linear = 0.0;
  double e = 0.0;   ///< e, mm or deg
  double ec = 0.0;  ///< ec' (per sample, or per second under that reading)
  RuleFiring firing;
  double u = 0.0;  ///< u(k), volts
};

class FuzzyLaw {
 public:
  /// universe_limit L > 0; ec_factor 1 (per sample) or 1 / T (per second); [voltage_min, voltage_max].
  FuzzyLaw(const FuzzyGains& gains, double universe_limit, double ec_factor, double voltage_min,
           double voltage_max) noexcept
      : g_(gains), universe_(universe_limit), ec_factor_(ec_factor), vmin_(voltage_min), vmax_(voltage_max) {}

  FuzzyStep step(const RuleTable& table, double e, double ec, double u_prev) const noexcept {
    FuzzyStep s;
    s.e = e;
    s.ec = ec_factor_ * ec;
    s.E_linear = g_.beta_error * e;
    s.EC_linear = g_.beta_error_change * s.ec;
    s.E = std::clamp(s.E_linear, -universe_, universe_);            // Fig. 5: beta^1 e on [-L, L]
    s.EC = std::clamp(s.EC_linear, -universe_, universe_);          // beta^2 ec' on [-L, L]
    s.firing = fire_rules(s.E, s.EC, universe_);                    // product AND
    const double du = g_.beta_output * defuzzify(table, s.firing);  // eq. 16: du = beta^3 y
    s.u = std::clamp(u_prev + du, vmin_, vmax_);                    // eq. 16: u(k) = u(k-1) + du(k), a bounded state
    return s;
  }

  double universe_limit() const noexcept { return universe_; }
  /// The factor applied to the per-sample ec before beta^2: 1, or 1 / T when read per second.
  double ec_factor() const noexcept { return ec_factor_; }

 private:
  FuzzyGains g_;
  double universe_, ec_factor_, vmin_, vmax_;
};

}  // namespace armbench::control
