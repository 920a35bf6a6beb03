#pragma once
// Helpers of the experiment tests: a scratch directory and case files derived from the
// committed experiments/*.yaml with absolute model paths.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#ifndef ARMBENCH_SOURCE_DIR
#error "ARMBENCH_SOURCE_DIR must be defined by the test's CMakeLists.txt"
#endif

namespace armbench::experiment::testing {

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

inline void replace_once(std::string& s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::runtime_error("test fixture: '" + from + "' not found");
  s.replace(pos, from.size(), to);
}

/// A fresh scratch directory under the test's working directory.
inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d = std::filesystem::current_path() / ("scratch_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// experiments/<name>.yaml with the model paths made absolute (so the copy can live anywhere);
/// `actuators` names another file of models/ (e.g. the identified model the thresholds follow).
inline std::string case_text(const std::string& name, const std::string& actuators = "rvm1_slide.actuators.yaml") {
  std::string t = read_text(source_dir() / "experiments" / (name + ".yaml"));
  const std::string models = (source_dir() / "models").string();
  replace_once(t, "../models/rvm1_slide.urdf", models + "/rvm1_slide.urdf");
  replace_once(t, "../models/rvm1_slide.actuators.yaml", models + "/" + actuators);
  return t;
}

}  // namespace armbench::experiment::testing
