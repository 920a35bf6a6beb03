// armbench: the command-line front end. Each subcommand lives in its own cmd_<name>.cpp and is
// listed in all_commands() (cli_program.cpp); main only parses, dispatches and maps exceptions to
// the documented exit codes.
#include <exception>
#include <iostream>
#include <new>
#include <optional>

#include "app/cli_program.hpp"
#include "app/command_registry.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/staging_dir.hpp"

int main(int argc, char** argv) {
  using namespace armbench::app;
  CliProgram cli;
  // SIGINT/SIGTERM/SIGHUP remove half-written staging directories (experiment/staging_dir.hpp).
  armbench::experiment::install_staging_cleanup_on_signals();
  if (const std::optional<int> code = cli.parse(argc, argv, std::cout, std::cerr)) return *code;
  try {
    return cli.run();
  } catch (const armbench::experiment::UsageError& e) {
    std::cerr << "armbench: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "armbench: error: out of memory (an input asks for more work than this machine holds)\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "armbench: error: " << e.what() << "\n";
    return kExitError;
  }
}
