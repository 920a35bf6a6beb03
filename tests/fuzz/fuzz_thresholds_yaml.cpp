// Fuzz target: the regression-gate reader (experiments/thresholds.yaml, experiment::load_thresholds).
// Oracle: fuzz_support.hpp (only ConfigErrors naming a file); every bound of an accepted file is
// finite and non-negative and every cycle within 1..1000 (thresholds.hpp).
#include <cmath>

#include "experiment/thresholds.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armbench::fuzz::ScratchInput input("experiments", "fuzz_thresholds.yaml");
  const std::string& file = input.write(data, size);
  armbench::experiment::Thresholds t;
  if (!armbench::fuzz::expect_only_config_errors([&] { t = armbench::experiment::load_thresholds(file); })) return 0;
  for (const armbench::experiment::ThresholdEntry& e : t.entries) {
    if (!(std::isfinite(e.max_bound) && e.max_bound >= 0.0 && std::isfinite(e.rms_bound) && e.rms_bound >= 0.0))
      armbench::fuzz::finding("an accepted thresholds file with a bound that is negative or not finite");
    if (e.cycle < 1 || e.cycle > 1000)
      armbench::fuzz::finding("an accepted thresholds file with a cycle outside 1..1000");
  }
  (void)armbench::experiment::format_threshold_table(armbench::experiment::check_thresholds(t, "case1", {}));
  return 0;
}
