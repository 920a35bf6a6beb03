// `armbench serve [--port 8080] [--bind 127.0.0.1] [--token T]`: the live dashboard (src/dashboard).
#include <iostream>
#include <memory>

#include "app/case_pictures.hpp"
#include "app/cli_validators.hpp"
#include "app/command_registry.hpp"
#include "dashboard/serve.hpp"
#include "experiment/cli_support.hpp"
#include "telemetry/exposure.hpp"

#ifndef ARMBENCH_SOURCE_DIR
#define ARMBENCH_SOURCE_DIR "."
#endif
#ifndef ARMBENCH_WEB_DIR
#define ARMBENCH_WEB_DIR "web"
#endif

namespace {

using namespace armbench;

struct ServeArgs {
  std::string bind = "127.0.0.1", token;
  int port = 8080;
  std::string cases = ARMBENCH_SOURCE_DIR "/experiments", results = ARMBENCH_SOURCE_DIR "/results";
  std::string runs = "dashboard-runs", web = ARMBENCH_WEB_DIR;
  bool no_render = false;
};

// A usage error (exit 1) for a bind or token that would expose the simulator unprotected.
void check_exposure(const ServeArgs& a) {
  if (const std::string error = telemetry::exposure_error(a.bind, a.token); !error.empty())
    throw experiment::UsageError(error);
}

std::function<int()> setup_serve(CLI::App& root) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* cmd =
      root.add_subcommand("serve", "Live dashboard: run cases from the browser, stream them (Foxglove WebSocket)");
  cmd->footer(armbench::app::kExitCodeFooter);
  cmd->add_option("--port", a->port, "TCP port (0: any free one, printed)")
      ->check(armbench::app::plain_integer(0, 65535));
  cmd->add_option("--bind", a->bind, "address to listen on (default 127.0.0.1; any other needs --token)");
  cmd->add_option("--token", a->token, "secret every request must carry (Bearer header or ?token=)");
  cmd->add_option("--cases", a->cases, "directory of the case files offered");
  cmd->add_option("--results", a->results, "results directory for learned state (initial_state: results)");
  cmd->add_option("--runs", a->runs, "where the runs' output directories go (default ./dashboard-runs)");
  cmd->add_option("--web", a->web, "the bundled page (web/, built by the build)");
  cmd->add_flag("--no-render", a->no_render, "no stills after a run (as armbench run --no-render)");
  return [a]() -> int {
    check_exposure(*a);
    dashboard::ServeOptions o;
    o.bind = a->bind;
    o.port = static_cast<unsigned short>(a->port);
    o.token = a->token;
    o.dirs = {a->cases, a->results, a->runs, a->web};
    if (!std::filesystem::is_regular_file(o.dirs.static_files / "index.html"))
      throw std::runtime_error("no dashboard page in " + o.dirs.static_files.string() +
                               " (built by the build from web/: npm ci there, then cmake --build)");
    if (!a->no_render)
      o.before_publish = [](const std::filesystem::path& case_file, const std::filesystem::path& staged) {
        armbench::app::render_case_pictures(case_file, staged, "", false);
      };
    return dashboard::serve(o);
  };
}

}  // namespace

namespace armbench::app {
std::function<int()> add_serve_command(CLI::App& root) { return setup_serve(root); }
}  // namespace armbench::app
