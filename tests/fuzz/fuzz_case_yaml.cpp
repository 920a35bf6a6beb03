// Fuzz target: the case-file reader (experiments/caseN.yaml, experiment::load_case), including the
// controller parameters it reads through the schema. Oracle: fuzz_support.hpp (only ConfigErrors
// naming a file); an accepted case has a positive finite control rate and at least one controller.
#include <cmath>

#include "experiment/case_config.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armbench::fuzz::ScratchInput input("experiments", "fuzz_case.yaml");
  const std::string& file = input.write(data, size);
  armbench::experiment::CaseConfig cfg;
  if (armbench::fuzz::expect_only_config_errors([&] { cfg = armbench::experiment::load_case(file); })) {
    if (!(std::isfinite(cfg.control_rate_hz) && cfg.control_rate_hz > 0.0))
      armbench::fuzz::finding("a case accepted with a control rate that is not positive and finite");
    if (cfg.controllers.empty()) armbench::fuzz::finding("a case accepted without a controller");
  }
  return 0;
}
