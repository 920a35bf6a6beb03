#pragma once
// The subcommands of the `armbench` program: one file per subcommand (cmd_<name>.cpp, which adds
// its options to the root CLI::App and returns its action), listed once in all_commands()
// (main.cpp). `render` is there only in a build with the renderer (ARMBENCH_BUILD_RENDER; the hw
// preset builds without it).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace armbench::app {

// Exit codes of the armbench program: 0 success; 1 usage error or unreachable target; 2 any other
// error (bad input names file, field and value); 3 a regression threshold was exceeded (run,
// reproduce); 4 rendering failed after every number was written (run, reproduce).
inline constexpr int kExitUsage = 1;
inline constexpr int kExitError = 2;
inline constexpr int kExitThresholdExceeded = 3;
inline constexpr int kExitRenderFailed = 4;
inline constexpr const char* kExitCodeFooter =
    "Exit codes: 0 ok, 1 usage, 2 error, 3 threshold exceeded, 4 rendering failed (numbers kept).";

/// Adds a subcommand to `root` and returns the function that runs it (exit code) once parsed.
using CommandSetup = std::function<std::function<int()>(CLI::App& root)>;

struct CommandEntry {
  std::string name;
  CommandSetup setup;
};

// One per cmd_<name>.cpp.
std::function<int()> add_export_command(CLI::App& root);
std::function<int()> add_fk_command(CLI::App& root);
std::function<int()> add_identify_command(CLI::App& root);
std::function<int()> add_ik_command(CLI::App& root);
std::function<int()> add_model_command(CLI::App& root);
std::function<int()> add_params_command(CLI::App& root);
std::function<int()> add_readings_command(CLI::App& root);
std::function<int()> add_render_command(CLI::App& root);  ///< only in a build with the renderer
std::function<int()> add_reproduce_command(CLI::App& root);
std::function<int()> add_run_command(CLI::App& root);
std::function<int()> add_serve_command(CLI::App& root);
std::function<int()> add_sweep_command(CLI::App& root);

/// Every subcommand of the program, in the order `armbench --help` lists them.
std::vector<CommandEntry> all_commands();

/// The program's argv exactly as given (set by main before parsing), for the manifests.
const std::vector<std::string>& invocation_argv();

}  // namespace armbench::app
