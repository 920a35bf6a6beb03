#pragma once
// The rule base of the fuzzy law (paper section 3.3, Fig. 5): labels, rule firing, height
// defuzzification, and the two tables a fuzzy law starts from (FLC: fixed; SOFC: empty).
//
// Inputs : the scaled error E = beta^1 e and error change EC = beta^2 ec (normalised universe).
// Outputs: a RuleFiring (which of the 7x7 rules fire and how strongly) and the defuzzified
//          output of a RuleTable for that firing.
//
// Seven evenly spaced triangular labels NB, NM, NS, ZO, PS, PM, PB sit at n * L / 3
// (n = -3..3) on the universe [-L, L]; inputs are saturated to the universe. Adjacent labels
// overlap so that the two labels covering a point sum to 1. With algebraic-product AND and
// height defuzzification (weighted average of the consequents, the weights sum to 1), the
// output is exactly the bilinear interpolation of the rule table; at most four rules fire and
// exactly one at a grid node. Firing and defuzzification are inline: every fuzzy joint runs them
// at every sample.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace armbench::control {

inline constexpr int kNumLabels = 7;  ///< NB, NM, NS, ZO, PS, PM, PB

/// Consequents u^l of the 49 rules, in output-universe units; [error label][error-change label].
using RuleTable = std::array<std::array<double, kNumLabels>, kNumLabels>;

/// The (at most) four rules that fire for one (E, EC): labels (ie, iec), (ie+1, iec), ...,
/// with membership grades w_e[a] of label ie+a and w_ec[b] of label iec+b.
struct RuleFiring {
  int ie = 0;   ///< lower error label index 0..5
  int iec = 0;  ///< lower error-change label index 0..5
  std::array<double, 2> w_e{1.0, 0.0};
  std::array<double, 2> w_ec{1.0, 0.0};
  /// Strength w_e^l w_ec^l of rule (ie + a, iec + b) (algebraic product).
  double strength(int a, int b) const noexcept { return w_e[a] * w_ec[b]; }
};

/// Membership of a saturated value x in [-L, L]: lower label index and the two grades.
inline void label_membership(double x, double universe_limit, int& lower, std::array<double, 2>& w) noexcept {
  const double spacing = universe_limit / 3.0;
  // Position on the label grid 0..6 (label n - 3 at grid index n), saturated to the universe.
  const double g = std::clamp(x / spacing + 3.0, 0.0, 6.0);
  int i = static_cast<int>(std::floor(g));
  if (i >= kNumLabels - 1) i = kNumLabels - 2;  // x at PB: use the last interval, grade 1 on PB
  const double frac = g - static_cast<double>(i);
  lower = i;
  w[0] = 1.0 - frac;  // triangular label i: 1 at its centre, 0 at the neighbours' centres
  w[1] = frac;
}

/// Firing of the rule base for scaled inputs (saturated to [-L, L] inside).
inline RuleFiring fire_rules(double scaled_error, double scaled_error_change, double universe_limit) noexcept {
  RuleFiring f;
  label_membership(scaled_error, universe_limit, f.ie, f.w_e);
  label_membership(scaled_error_change, universe_limit, f.iec, f.w_ec);
  return f;
}

/// Height defuzzification with product inference: sum_l w^l u^l / sum_l w^l (sum_l w^l = 1).
inline double defuzzify(const RuleTable& table, const RuleFiring& f) noexcept {
  double num = 0.0;
  double den = 0.0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      const double s = f.strength(a, b);
      num += s * table[f.ie + a][f.iec + b];
      den += s;
    }
  return num / den;  // den == 1 up to rounding; dividing keeps the height method exact
}

/// The state-evaluation (MacVicar-Whelan) table of the plain FLC: consequent label
/// sat(i + j) over label indices -3..3 of e and ec, at positions n * L / 3.
RuleTable state_evaluation_table(double universe_limit) noexcept;

/// All-zero table: the SOFC's starting point (it learns from nothing).
RuleTable zero_table() noexcept;

}  // namespace armbench::control
