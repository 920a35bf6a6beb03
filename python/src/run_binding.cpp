// armbench._core.run_case: `armbench run` from Python. The same case runner (run_case) and the same
// --out policy (check_run_target) as the CLI, with the GIL released while the case runs; the Python
// wrapper armbench.run() loads what it wrote into pandas DataFrames.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "bindings.hpp"
#include "control/controller_kinds.hpp"
#include "experiment/case_runner.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/overrides.hpp"
#include "experiment/results_format.hpp"
#include "experiment/run_target.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace armbench::python {
namespace {

struct RunRequest {
  std::string case_yaml, out;
  std::optional<std::vector<std::string>> controllers;
  std::optional<int> cycles;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> initial_state, actuators;
  std::vector<std::string> overrides;  ///< "KEY=VALUE", as --set (experiment/overrides.hpp)
  int jobs = 2;
  bool force = false, quiet = true;
};

experiment::RunOptions options_of(const RunRequest& r) {
  experiment::RunOptions o;
  o.out = r.out;
  if (r.controllers) {
    if (r.controllers->empty()) throw experiment::UsageError("controllers: an empty list names no controller");
    for (const std::string& c : *r.controllers)
      if (c.empty()) throw experiment::UsageError("controllers: an empty controller name");
    o.controllers = *r.controllers;
  }
  if (r.cycles && (*r.cycles < 1 || *r.cycles > 1000))
    throw experiment::UsageError("cycles: " + std::to_string(*r.cycles) + " is outside 1..1000");
  if (r.jobs < 1 || r.jobs > 64) throw experiment::UsageError("jobs: " + std::to_string(r.jobs) + " is outside 1..64");
  o.cycles = r.cycles;
  o.seed = r.seed;
  if (r.initial_state) o.initial_state_dir = *r.initial_state;
  if (r.actuators) o.actuators = *r.actuators;
  o.overrides = experiment::parse_overrides(r.overrides);
  o.jobs = r.jobs;
  o.quiet = r.quiet;
  o.argv = {"python", "armbench.run", r.case_yaml, "--out", r.out};
  return o;
}

/// What the run wrote, for the Python side to load: file names come from results_format.hpp.
py::dict describe(const experiment::CaseResult& res) {
  py::dict d;
  d["case"] = res.case_name;
  d["dir"] = res.dir;
  d["metrics_file"] = res.dir / std::string(experiment::kMetricsFileName);
  d["wall_time_s"] = res.wall_time_s;
  d["simulated_time_s"] = res.simulated_time_s;
  py::list series;
  py::dict learned;
  for (const auto& [controller, reported] : res.reported_cycles) {
    learned[py::str(controller)] = res.dir / experiment::learned_state_file_name(controller);
    for (const auto& entry : fs::directory_iterator(res.dir))
      if (auto cycle = experiment::timeseries_cycle(entry.path().filename().string(), controller))
        series.append(py::make_tuple(controller, *cycle, entry.path()));
  }
  d["timeseries"] = series;
  d["learned_state_files"] = learned;
  d["reported_cycles"] = res.reported_cycles;
  return d;
}

py::dict run_case(const RunRequest& r) {
  const experiment::RunOptions o = options_of(r);
  experiment::CaseResult res;
  {
    py::gil_scoped_release release;
    experiment::check_run_target(r.case_yaml, o, r.force);
    res = experiment::run_case(r.case_yaml, o);
  }
  return describe(res);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def(
      "run_case",
      [](std::string case_yaml, std::string out, std::optional<std::vector<std::string>> controllers,
         std::optional<int> cycles, std::optional<std::uint64_t> seed, std::optional<std::string> initial_state,
         std::optional<std::string> actuators, std::vector<std::string> overrides, int jobs, bool force, bool quiet) {
        return run_case(RunRequest{std::move(case_yaml), std::move(out), std::move(controllers), cycles, seed,
                                   std::move(initial_state), std::move(actuators), std::move(overrides), jobs, force,
                                   quiet});
      },
      py::arg("case_yaml"), py::arg("out"), py::arg("controllers") = py::none(), py::arg("cycles") = py::none(),
      py::arg("seed") = py::none(), py::arg("initial_state") = py::none(), py::arg("actuators") = py::none(),
      py::arg("overrides") = std::vector<std::string>{}, py::arg("jobs") = 2, py::arg("force") = false,
      py::arg("quiet") = true,
      R"doc(Runs a case file as `armbench run CASE --out OUT` does and returns what it wrote (file paths).
overrides: "KEY=VALUE" texts, as `--set KEY=VALUE` (experiment/overrides.hpp).

The --out policy applies: a new path or an empty directory is written, a previous run's output only
with force=True, anything else raises OutputRefused before anything is written. The GIL is
released while the case runs. Use armbench.run() for the results as pandas DataFrames.)doc");
  m.def(
      "controller_kinds",
      [] {
        std::vector<std::string> names;
        for (const auto& p : control::kPresets) names.emplace_back(p.name);
        return names;
      },
      "The controller kinds: flc, sofc, sfrbfnc, pid, hfnc, sofc_pid.");
}

}  // namespace armbench::python
