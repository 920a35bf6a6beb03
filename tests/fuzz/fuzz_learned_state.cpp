// Fuzz target: the learned-state reader (learned_<controller>.txt, experiment::load_learned_state_file
// -> control::read_learned_state), on the controllers of experiments/case1.yaml (the sizes the
// committed files have). The controller is the one the text's second word names (the file's header),
// else the case's first. Oracle: fuzz_support.hpp (only ConfigErrors naming a file); an accepted
// state saves, loads into a fresh controller and saves again to the same text, and the controller
// then gives finite commands (no NaN or overflow reaches learned state or output).
#include <array>
#include <cmath>
#include <sstream>

#include "control/controller_factory.hpp"
#include "experiment/case_config.hpp"
#include "experiment/learned_state.hpp"
#include "fuzz_support.hpp"

namespace {

const armbench::experiment::CaseConfig& case1() {
  static const armbench::experiment::CaseConfig cfg =
      armbench::experiment::load_case(std::string(ARMBENCH_SOURCE_DIR) + "/experiments/case1.yaml");
  return cfg;
}

const armbench::control::ControllerConfig& config_named_in(const std::string& text) {
  std::istringstream words(text);
  std::string header, name;
  words >> header >> name;
  const armbench::experiment::ControllerRun* run = case1().find(name);
  return (run ? *run : case1().controllers.front()).config;
}

std::string saved(const armbench::control::Controller& c) {
  std::ostringstream out;
  c.save_learned_state(out);
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace armbench;
  static fuzz::ScratchInput input("state", "learned.txt");
  const std::string& file = input.write(data, size);
  const control::ControllerConfig& cfg = config_named_in(std::string(reinterpret_cast<const char*>(data), size));
  auto c = control::make_controller(cfg);
  if (!fuzz::expect_only_config_errors(
          [&] { experiment::load_learned_state_file(*c, file, "case.yaml", 1, "initial_state_from"); }))
    return 0;
  const std::string text = saved(*c);
  auto fresh = control::make_controller(cfg);
  std::istringstream in(text);
  try {
    fresh->load_learned_state(in);
  } catch (const std::exception& e) {
    fuzz::finding(std::string("an accepted learned state does not load back: ") + e.what());
  }
  if (saved(*fresh) != text) fuzz::finding("an accepted learned state loads back differently");
  std::array<double, kNumJoints> r{}, y{}, u{};
  for (std::int64_t k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < kNumJoints; ++i) y[i] = (k == 1 ? 1.0 : -1.0) * static_cast<double>(i + 1);
    c->update(k, r, y, u);
    for (double v : u)
      if (!std::isfinite(v)) fuzz::finding("a command that is not finite after an accepted learned state");
  }
  return 0;
}
