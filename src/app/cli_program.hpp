#pragma once
// The `armbench` command line as an object: the root CLI::App with every subcommand of
// all_commands(), parsed and dispatched. main() is a thin shell around it, and the CLI fuzz target
// (tests/fuzz/fuzz_cli.cpp) parses with exactly the same options and validators without running
// a command.
//
// Inputs : argv. Outputs: nullopt when a subcommand was parsed and run() may be called, or the
//          exit status of a parse that ends the program: 0 for --help / --version, kExitUsage (1)
//          for an unknown subcommand or any usage error (messages written to `out` / `err`).
#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <map>
#include <optional>

namespace armbench::app {

class CliProgram {
 public:
  CliProgram();
  CliProgram(const CliProgram&) = delete;
  CliProgram& operator=(const CliProgram&) = delete;

  std::optional<int> parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err);
  /// Runs the parsed subcommand; its exit status. Exceptions propagate (main maps them to 1 or 2).
  int run();

 private:
  CLI::App root_;
  std::map<CLI::App*, std::function<int()>> runners_;
};

}  // namespace armbench::app
