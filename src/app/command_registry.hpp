#pragma once
// Subcommands of the `armbench` program register themselves here, one file per subcommand
// (cmd_<name>.cpp), so each layer's command lives beside nothing but its own code.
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

std::vector<CommandEntry>& command_registry();

/// `static const bool registered = register_command("fk", setup);` in a cmd_*.cpp file.
bool register_command(std::string name, CommandSetup setup);

}  // namespace armbench::app
