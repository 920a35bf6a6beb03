#pragma once
// Helpers of the identification tests: scratch directories, case files with absolute model
// paths, a perturbed model file, a recorded run of it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/actuator_model.hpp"
#include "model/actuator_schema.hpp"
#include "model/actuator_writer.hpp"

namespace armbench::identify::testing {

inline std::filesystem::path source_dir() { return ARMBENCH_SOURCE_DIR; }

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d = std::filesystem::current_path() / ("scratch_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  return s.replace(pos, from.size(), to);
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
