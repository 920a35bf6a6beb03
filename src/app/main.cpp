// armbench: the command-line front end. Each subcommand lives in its own cmd_<name>.cpp and is
// listed in all_commands(); main only parses and dispatches.
#include <exception>
#include <iostream>
#include <map>
#include <new>
#include <string>

#include "app/command_registry.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/staging_dir.hpp"

#ifndef ARMBENCH_VERSION
#define ARMBENCH_VERSION "unknown"
#endif

namespace armbench::app {

std::vector<CommandEntry> all_commands() {
  return {
      {"export", add_export_command},
      {"fk", add_fk_command},
      {"identify", add_identify_command},
      {"ik", add_ik_command},
      {"model", add_model_command},
      {"params", add_params_command},
      {"readings", add_readings_command},
#ifdef ARMBENCH_HAVE_RENDER
      {"render", add_render_command},
#endif
      {"reproduce", add_reproduce_command},
      {"run", add_run_command},
      {"serve", add_serve_command},
      {"sweep", add_sweep_command},
  };
}

namespace {

/// `armbench rn`: name the unknown subcommand (CLI11 would only say that one is required).
int check_subcommand_name(int argc, char** argv, const std::vector<CommandEntry>& entries) {
  if (argc < 2 || argv[1][0] == '-') return 0;
  std::string known;
  for (const CommandEntry& e : entries) {
    if (e.name == argv[1]) return 0;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  std::cerr << "armbench: error: unknown subcommand '" << argv[1] << "' (one of: " << known << "; see --help)\n";
  return kExitUsage;
}

std::vector<std::string>& argv_storage() {
  static std::vector<std::string> argv;
  return argv;
}

}  // namespace

const std::vector<std::string>& invocation_argv() { return argv_storage(); }

}  // namespace armbench::app

int main(int argc, char** argv) {
  using namespace armbench::app;
  CLI::App root{"armbench: a testbed for learning robot controllers on a simulated RV-M1 with slide"};
  root.require_subcommand(1);
  argv_storage().assign(argv, argv + argc);
  // The same version as every manifest's "armbench_version" (CMake's PROJECT_VERSION).
  root.set_version_flag("--version", std::string("armbench ") + ARMBENCH_VERSION);

  const std::vector<CommandEntry> entries = all_commands();
  std::map<CLI::App*, std::function<int()>> runners;
  for (const CommandEntry& e : entries) {
    const std::size_t before = root.get_subcommands({}).size();
    std::function<int()> run = e.setup(root);
    auto subs = root.get_subcommands({});
    if (subs.size() > before) runners[subs.back()] = std::move(run);
  }

  // SIGINT/SIGTERM/SIGHUP remove half-written staging directories (experiment/staging_dir.hpp).
  armbench::experiment::install_staging_cleanup_on_signals();
  if (const int code = check_subcommand_name(argc, argv, entries)) return code;
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 1, as documented (not CLI11's 105-114).
    return root.exit(e) == 0 ? 0 : kExitUsage;
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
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
  return kExitUsage;
}
