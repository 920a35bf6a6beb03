#pragma once
// A fuzzy joint's rule base as a fuzzy inference system for the MATLAB Fuzzy Logic Toolbox (.fis)
// and fuzzylite (.fll), evaluating to the core's fuzzy law (control/fuzzy/rule_base.hpp).
//
// Input : FuzzyJointSystem: the 7x7 rule table (a learned SOFC table or the FLC's fixed one), the
//         universe limit L and the output range (the consequent bound).
// Output: the text of a zero-order Sugeno system: inputs E (= beta^1 e) and EC (= beta^2 ec'),
//         seven labels NB..PB at n L / 3 (triangles; the outer two flat beyond +-L, out to +-2L),
//         one constant output term per rule (the consequent), product AND, weighted-average
//         defuzzification: exactly the core's product inference and height defuzzification, so
//         dU(E, EC) = defuzzify(table, fire_rules(E, EC, L)) for E, EC saturated to [-L, L] (the
//         .fll locks its inputs to the range; give the .fis saturated inputs). The core's du of
//         eq. 16 is beta^3 dU: the scaling factors stay outside, listed in FuzzyJointSystem.
// Numbers are written with 17 significant digits (exact round trip).
#include <string>

#include "control/fuzzy/fuzzy_law.hpp"
#include "control/fuzzy/rule_base.hpp"

namespace armbench::exporting {

struct FuzzyJointSystem {
  std::string name;             ///< e.g. "sofc_J1": the system's name in the file
  control::RuleTable table{};   ///< [error label][error-change label], output-universe units
  double universe_limit = 1.0;  ///< L
  double output_limit = 1.0;    ///< |consequent| bound: the output's range
  control::FuzzyGains gains;    ///< beta^1, beta^2, beta^3 (documentation of the scaling)
};

std::string to_fis(const FuzzyJointSystem& system);
std::string to_fll(const FuzzyJointSystem& system);

}  // namespace armbench::exporting
