#include "export/run_export.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/config_error.hpp"
#include "experiment/case_config.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"
#include "export/controller_fuzzy_systems.hpp"
#include "export/fuzzy_system_files.hpp"
#include "export/mat_file.hpp"

namespace fs = std::filesystem;

namespace armbench::exporting {
namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The case's controllers that the run directory holds a learned state of.
std::map<std::string, control::ControllerConfig> run_controllers(const experiment::CaseConfig& cfg,
                                                                 const fs::path& run_dir) {
  std::map<std::string, control::ControllerConfig> found;
  for (const auto& c : cfg.controllers)
    if (fs::is_regular_file(run_dir / experiment::learned_state_file_name(c.name))) found.emplace(c.name, c.config);
  if (found.empty())
    throw std::runtime_error(run_dir.string() + ": no learned_<controller>.txt of a controller of " +
                             cfg.file.string() + " (is it a run directory of this case?)");
  return found;
}

/// The run's manifest.json lists the overrides it was made with ("overrides", absent when none):
/// they must be the ones given, or the exported fuzzy laws would not be the run's.
void check_run_overrides(const fs::path& run_dir, const experiment::Overrides& given) {
  const fs::path file = run_dir / std::string(experiment::kManifestFileName);
  if (!fs::is_regular_file(file)) return;  // a run of armbench.run() without a manifest: nothing to compare
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(read_text(file));
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file.string(), 0, "", "", std::string("not JSON: ") + e.what());
  }
  std::vector<std::string> ran;
  if (manifest.contains("overrides") && manifest["overrides"].is_array())
    for (const auto& t : manifest["overrides"])
      if (t.is_string()) ran.push_back(t.get<std::string>());
  const std::vector<std::string> texts = experiment::override_texts(given);
  if (ran == texts) return;
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& t : v) s += (s.empty() ? "--set " : " --set ") + t;
    return s.empty() ? std::string("none") : s;
  };
  throw ConfigError(file.string(), 0, "overrides", joined(ran),
                    "the run was made with these overrides, the export was given " + joined(texts) +
                        ": pass the run's own --set (in the same order)");
}

}  // namespace

ExportResult export_run(const ExportOptions& o) {
  if (!fs::is_regular_file(o.run_dir / std::string(experiment::kMetricsFileName)))
    throw std::runtime_error(o.run_dir.string() + ": no " + std::string(experiment::kMetricsFileName) +
                             " (not a run directory)");
  const experiment::CaseConfig cfg = experiment::load_case(o.case_yaml, o.overrides);
  check_run_overrides(o.run_dir, o.overrides);
  experiment::check_output_target(o.out, experiment::OutputKind::exported, o.force, {o.run_dir, o.case_yaml});
  const auto controllers = run_controllers(cfg, o.run_dir);
  experiment::StagingDir staging(o.out);
  ExportResult result{o.out, {"results.mat"}};
  write_run_mat(o.run_dir, controllers, staging.path() / "results.mat");
  for (const auto& [name, config] : controllers) {
    const std::string state = read_text(o.run_dir / experiment::learned_state_file_name(name));
    for (const FuzzyJointSystem& s : controller_fuzzy_systems(config, name, state)) {
      experiment::write_file_atomically(staging.path() / (s.name + ".fis"), to_fis(s));
      experiment::write_file_atomically(staging.path() / (s.name + ".fll"), to_fll(s));
      result.files.push_back(s.name + ".fis");
      result.files.push_back(s.name + ".fll");
    }
  }
  nlohmann::json manifest;
  manifest["tool"] = "armbench";  // the identification of every armbench manifest (manifest.hpp)
  manifest["armbench_output"] = experiment::output_kind_name(experiment::OutputKind::exported);
  manifest["run_dir"] = fs::absolute(o.run_dir).string();
  manifest["case"] = fs::absolute(o.case_yaml).string();
  if (!o.overrides.empty()) manifest["overrides"] = experiment::override_texts(o.overrides);
  manifest["files"] = result.files;
  experiment::write_file_atomically(staging.path() / std::string(experiment::kManifestFileName),
                                    manifest.dump(2) + "\n");
  staging.commit();
  return result;
}

}  // namespace armbench::exporting
