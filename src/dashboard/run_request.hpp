#pragma once
// A run asked for by the dashboard, checked completely before anything starts.
//
// Input  : the JSON body of POST /api/run (every field optional but `case`; unknown fields refused):
//   {"case": "case2",                       a case file <cases_dir>/<case>.yaml
//    "case_text": "...",                    or that case edited in the page (YAML text)
//    "controllers": ["sofc", "sfrbfnc"],    a subset of the case's controllers (default: all)
//    "initial_state": "none" | "results" | "run:<id>",   learned state from nothing, from
//                                           <results_dir>/<the case's initial_state_from>/ (as
//                                           armbench reproduce chains them), or an earlier dashboard run
//    "cycles": 1..1000,                     override of the case's cycles
//    "speed": 1,                            simulated s per wall s (1 = real time, 200 Hz)
//    "parameters": {"sofc.gamma": [0.7, 0.7, 0.7, 0.7, 0.7], "rbfn.eta": 10,
//                   "controllers.sfrbfnc.sofc.varsigma": [0.4, 0.5, 0.5, 0.5, 0.5], ...}}
//          parameters are keys of the controller schema (docs/parameters.md), whole values (a
//          number, true/false, a choice name or a list), case-wide (every controller) or, as
//          controllers.<name>.<key>, one controller's own (run_parameters.hpp).
// Work   : each parameter is checked by the schema (the same bounds as the files) and becomes an
//          override "parameters.<key>=<value>" or "controllers.<name>.<key>=<value>"
//          (experiment/overrides.hpp, `armbench run --set`);
//          the case (or its edited text) is written to <runs_dir>/<id>.case.yaml (model paths
//          made absolute, initial_state_from replaced by the choice above) and read back with the
//          overrides by the case reader and validate_case_inputs (everything `armbench run`
//          checks before its first step), and the --out policy is applied to <runs_dir>/<id>.
// Output : a RunPlan, or RequestError naming the field and the problem (the derived case file is
//          then removed: nothing is left behind). `armbench run <id>.case.yaml --out <id> --set ...`
//          (the manifest's argv) repeats the run.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/case_runner.hpp"

namespace armbench::dashboard {

struct ServeDirs {
  std::filesystem::path cases, results, runs, static_files;
};

class RequestError : public std::runtime_error {
 public:
  RequestError(std::string field, const std::string& message) : std::runtime_error(message), field_(std::move(field)) {}
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

struct RunPlan {
  std::string id, case_name;
  std::vector<std::string> controllers;  ///< what runs (the request's, or every one of the case)
  std::filesystem::path case_file;       ///< the derived case file
  experiment::RunOptions options;        ///< out = <runs_dir>/<id>
  double speed = 1.0;
  double sample_period_s = 0.005;
};

/// `serial`: the run number the id starts from (the first free <case>-NNNN at or after it is used).
RunPlan plan_run(const nlohmann::json& body, const ServeDirs& dirs, int serial);

/// The case for the form: its controllers, its text and the paper's parameters per joint
/// ("parameters": case-wide, "controller_parameters": each controller's own; run_parameters.hpp).
nlohmann::json case_description(const ServeDirs& dirs, const std::string& case_name);
/// The case files of <cases_dir> that read as cases: [{name, description, controllers}].
nlohmann::json case_list(const ServeDirs& dirs);

}  // namespace armbench::dashboard
