// armbench: the command-line front end. Each subcommand lives in its own cmd_<name>.cpp and is
// listed in all_commands(); main only parses and dispatches.
#include <exception>
#include <iostream>
#include <map>

#include "app/command_registry.hpp"

namespace armbench::app {

std::vector<CommandEntry> all_commands() {
  return {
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
  };
}

}  // namespace armbench::app

int main(int argc, char** argv) {
  using namespace armbench::app;
  CLI::App root{"armbench: a testbed for learning robot controllers on a simulated RV-M1 with slide"};
  root.require_subcommand(1);
  root.set_version_flag("--version", std::string("armbench 0.1.0"));

  const std::vector<CommandEntry> entries = all_commands();
  std::map<CLI::App*, std::function<int()>> runners;
  for (const CommandEntry& e : entries) {
    const std::size_t before = root.get_subcommands({}).size();
    std::function<int()> run = e.setup(root);
    auto subs = root.get_subcommands({});
    if (subs.size() > before) runners[subs.back()] = std::move(run);
  }

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const std::exception& e) {
    std::cerr << "armbench: error: " << e.what() << "\n";
    return 2;
  }
  return 1;
}
