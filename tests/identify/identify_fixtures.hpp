#pragma once
// Helpers of the identification tests: those of the experiment tests (scratch directories, file
// text), and case files whose actuator model can be swapped.
#include <filesystem>
#include <string>

#include "../experiment/test_support.hpp"

#include "model/actuator_model.hpp"
#include "model/actuator_schema.hpp"
#include "model/actuator_writer.hpp"

namespace armbench::identify::testing {

using experiment::testing::read_text;
using experiment::testing::scratch;
using experiment::testing::source_dir;
using experiment::testing::write_text;

/// `s` with the first `from` replaced by `to` (throws when absent: a broken fixture).
inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  experiment::testing::replace_once(s, from, to);
  return s;
}

/// experiments/<name>.yaml with absolute model paths; `actuators` replaces the actuator file.
inline std::string case_text(const std::string& name, const std::filesystem::path& actuators = {}) {
  std::string t = read_text(source_dir() / "experiments" / (name + ".yaml"));
  const std::string models = (source_dir() / "models").string();
  t = replace_once(t, "../models/rvm1_slide.urdf", models + "/rvm1_slide.urdf");
  return replace_once(t, "../models/rvm1_slide.actuators.yaml",
                      actuators.empty() ? models + "/rvm1_slide.actuators.yaml" : actuators.string());
}

inline model::ActuatorSet nominal_actuators() {
  return model::load_actuators((source_dir() / "models/rvm1_slide.actuators.yaml").string());
}

}  // namespace armbench::identify::testing
