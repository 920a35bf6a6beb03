// `armbench export RUN_DIR --case CASE.yaml --out DIR`: a run for MATLAB and fuzzylite users
// (src/export/run_export.hpp): results.mat (metrics, time series, learned states, rule tables) and
// one .fis / .fll fuzzy inference system per fuzzy joint of every controller with a fuzzy law.
//
// Inputs : the run directory (of `armbench run`), the case file it was run from, the --set it was run
//          with, --out, --force.
// Outputs: the files above and manifest.json in --out, published by one rename; the list on stdout.
// Errors : a bad case file, a directory that is not a run of the case (or was run with other --set
//          overrides than those given), an --out the policy refuses:
//          exit 2 with the message (main.cpp).
#include <iostream>
#include <memory>

#include "app/command_registry.hpp"
#include "app/set_option.hpp"
#include "export/run_export.hpp"

namespace armbench::app {
namespace {

std::function<int()> setup_export(CLI::App& root) {
  auto o = std::make_shared<exporting::ExportOptions>();
  CLI::App* cmd = root.add_subcommand(
      "export",
      "A run directory as MATLAB .mat, and its fuzzy laws as .fis (Fuzzy Logic Toolbox) and .fll (fuzzylite)");
  cmd->footer(kExitCodeFooter);
  cmd->add_option("run_dir", o->run_dir, "a run directory of `armbench run`, e.g. results/case2")->required();
  cmd->add_option("--case", o->case_yaml, "the case file it was run from (its controllers' parameters)")->required();
  cmd->add_option("--out", o->out, "new directory for the exported files (an existing one only with --force)")
      ->required();
  cmd->add_flag("--force", o->force, "replace --out when it holds a previous armbench export");
  auto sets = std::make_shared<std::vector<std::string>>();
  add_set_option(cmd, *sets)
      ->description(
          "KEY=VALUE, repeatable: the --set the run was made with (its manifest's "
          "\"overrides\"; another list is refused)");
  return [o, sets]() {
    o->overrides = experiment::parse_overrides(*sets);
    const exporting::ExportResult r = exporting::export_run(*o);
    for (const std::string& f : r.files) std::cout << (r.dir / f).string() << "\n";
    return 0;
  };
}

}  // namespace

std::function<int()> add_export_command(CLI::App& root) { return setup_export(root); }

}  // namespace armbench::app
