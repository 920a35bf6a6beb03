#include "app/cli_program.hpp"

#include <ostream>
#include <string>
#include <vector>

#include "app/command_registry.hpp"

#ifndef ARMBENCH_VERSION
#define ARMBENCH_VERSION "unknown"
#endif

namespace armbench::app {

std::vector<CommandEntry> all_commands() {
  return {
      {"export", add_export_command},       {"fk", add_fk_command},
      {"identify", add_identify_command},   {"ik", add_ik_command},
      {"model", add_model_command},         {"params", add_params_command},
      {"readings", add_readings_command},
#ifdef ARMBENCH_HAVE_RENDER
      {"render", add_render_command},
#endif
      {"reproduce", add_reproduce_command}, {"run", add_run_command},
      {"serve", add_serve_command},         {"sweep", add_sweep_command},
  };
}

namespace {

std::vector<std::string>& argv_storage() {
  static std::vector<std::string> argv;
  return argv;
}

/// `armbench rn`: name the unknown subcommand (CLI11 would only say that one is required).
bool is_unknown_subcommand(int argc, const char* const* argv, std::ostream& err) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::string known;
  for (const CommandEntry& e : all_commands()) {
    if (e.name == argv[1]) return false;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  err << "armbench: error: unknown subcommand '" << std::string(argv[1]).substr(0, 80) << "' (one of: " << known
      << "; see --help)\n";
  return true;
}

}  // namespace

CliProgram::CliProgram() : root_("armbench: a testbed for learning robot controllers on a simulated RV-M1 with slide") {
  root_.require_subcommand(1);
  // The same version as every manifest's "armbench_version" (CMake's PROJECT_VERSION).
  root_.set_version_flag("--version", std::string("armbench ") + ARMBENCH_VERSION);
  for (const CommandEntry& e : all_commands()) {
    const std::size_t before = root_.get_subcommands({}).size();
    std::function<int()> run = e.setup(root_);
    auto subs = root_.get_subcommands({});
    if (subs.size() > before) runners_[subs.back()] = std::move(run);
  }
}

const std::vector<std::string>& invocation_argv() { return argv_storage(); }

std::optional<int> CliProgram::parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  argv_storage().assign(argv, argv + argc);
  if (is_unknown_subcommand(argc, argv, err)) return kExitUsage;
  try {
    root_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error exits 1, as documented (not CLI11's 105-114).
    return root_.exit(e, out, err) == 0 ? 0 : kExitUsage;
  }
  return std::nullopt;
}

int CliProgram::run() {
  for (auto& [sub, run] : runners_) {
    if (sub->parsed()) return run();
  }
  return kExitUsage;
}

}  // namespace armbench::app
