#include "export/fuzzy_system_files.hpp"

#include <array>
#include <cstdio>
#include <sstream>
#include <string_view>

namespace armbench::exporting {
namespace {

constexpr std::array<std::string_view, control::kNumLabels> kLabels = {"NB", "NM", "NS", "ZO", "PS", "PM", "PB"};
constexpr int kLast = control::kNumLabels - 1;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The corner points of label i (0..6) on [-L, L]: a triangle around (i - 3) L / 3, the outer two
/// flat out to +-2L (the core saturates its inputs, so their grade stays 1 beyond +-L).
std::array<double, 4> label_points(int i, double L) {
  const double step = L / 3.0, centre = (i - 3) * step;
  if (i == 0) return {-2.0 * L, -2.0 * L, centre, centre + step};
  if (i == kLast) return {centre - step, centre, 2.0 * L, 2.0 * L};
  return {centre - step, centre, centre + step, 0.0};
}

/// "a b c" of a triangle, "a b c d" of an outer label's trapezoid. (Streams, not string +: GCC 12's
/// -Wrestrict misfires on chains of std::string concatenation.)
struct Points {
  int label;
  double L;
};
std::ostream& operator<<(std::ostream& o, const Points& p) {
  const auto c = label_points(p.label, p.L);
  o << num(c[0]) << " " << num(c[1]) << " " << num(c[2]);
  if (p.label == 0 || p.label == kLast) o << " " << num(c[3]);
  return o;
}

/// The output term of rule (ie, iec): R<ie+1>_<iec+1>.
struct RuleTerm {
  int ie, iec;
};
std::ostream& operator<<(std::ostream& o, const RuleTerm& r) { return o << "R" << r.ie + 1 << "_" << r.iec + 1; }

void fis_input(std::ostream& o, int index, std::string_view name, double L) {
  o << "[Input" << index << "]\nName='" << name << "'\nRange=[" << num(-L) << " " << num(L) << "]\nNumMFs=7\n";
  for (int i = 0; i < control::kNumLabels; ++i)
    o << "MF" << i + 1 << "='" << kLabels[i] << "':'" << (i == 0 || i == kLast ? "trapmf" : "trimf") << "',["
      << Points{i, L} << "]\n";
  o << "\n";
}

void fll_input(std::ostream& o, std::string_view name, double L) {
  o << "InputVariable: " << name << "\n  enabled: true\n  range: " << num(-L) << " " << num(L)
    << "\n  lock-range: true\n";
  for (int i = 0; i < control::kNumLabels; ++i)
    o << "  term: " << kLabels[i] << (i == 0 || i == kLast ? " Trapezoid " : " Triangle ") << Points{i, L} << "\n";
}

}  // namespace

std::string to_fis(const FuzzyJointSystem& sys) {
  std::ostringstream o;
  o << "[System]\nName='" << sys.name
    << "'\nType='sugeno'\nVersion=2.0\nNumInputs=2\nNumOutputs=1\nNumRules=49\nAndMethod='prod'\n"
       "OrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n\n";
  fis_input(o, 1, "E", sys.universe_limit);
  fis_input(o, 2, "EC", sys.universe_limit);
  o << "[Output1]\nName='dU'\nRange=[" << num(-sys.output_limit) << " " << num(sys.output_limit) << "]\nNumMFs=49\n";
  for (int ie = 0, mf = 1; ie < control::kNumLabels; ++ie)
    for (int iec = 0; iec < control::kNumLabels; ++iec, ++mf)
      o << "MF" << mf << "='" << RuleTerm{ie, iec} << "':'constant',[" << num(sys.table[ie][iec]) << "]\n";
  o << "\n[Rules]\n";
  for (int ie = 0, mf = 1; ie < control::kNumLabels; ++ie)
    for (int iec = 0; iec < control::kNumLabels; ++iec, ++mf)
      o << ie + 1 << " " << iec + 1 << ", " << mf << " (1) : 1\n";
  return o.str();
}

std::string to_fll(const FuzzyJointSystem& sys) {
  std::ostringstream o;
  o << "Engine: " << sys.name << "\ndescription: armbench fuzzy law of one joint: E = beta1 e, EC = beta2 ec, "
    << "du = beta3 dU (V) with beta1 = " << num(sys.gains.beta_error)
    << ", beta2 = " << num(sys.gains.beta_error_change) << ", beta3 = " << num(sys.gains.beta_output) << "\n";
  fll_input(o, "E", sys.universe_limit);
  fll_input(o, "EC", sys.universe_limit);
  o << "OutputVariable: dU\n  enabled: true\n  range: " << num(-sys.output_limit) << " " << num(sys.output_limit)
    << "\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n"
       "  lock-previous: false\n";
  for (int ie = 0; ie < control::kNumLabels; ++ie)
    for (int iec = 0; iec < control::kNumLabels; ++iec)
      o << "  term: " << RuleTerm{ie, iec} << " Constant " << num(sys.table[ie][iec]) << "\n";
  o << "RuleBlock: rules\n  enabled: true\n  conjunction: AlgebraicProduct\n  disjunction: AlgebraicSum\n"
       "  implication: none\n  activation: General\n";
  for (int ie = 0; ie < control::kNumLabels; ++ie)
    for (int iec = 0; iec < control::kNumLabels; ++iec)
      o << "  rule: if E is " << kLabels[ie] << " and EC is " << kLabels[iec] << " then dU is " << RuleTerm{ie, iec}
        << "\n";
  return o.str();
}

}  // namespace armbench::exporting
