#pragma once
// Subcommands of the `armbench` program register themselves here, one file per subcommand
// (cmd_<name>.cpp), so each layer's command lives beside nothing but its own code.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace armbench::app {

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
