#include "control/fuzzy/rule_base.hpp"

#include <algorithm>

namespace armbench::control {

RuleTable state_evaluation_table(double universe_limit) noexcept {
  RuleTable t{};
  const double spacing = universe_limit / 3.0;
  for (int i = 0; i < kNumLabels; ++i)
    for (int j = 0; j < kNumLabels; ++j) t[i][j] = spacing * std::clamp((i - 3) + (j - 3), -3, 3);
  return t;
}

RuleTable zero_table() noexcept { return RuleTable{}; }

}  // namespace armbench::control
