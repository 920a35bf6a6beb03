#pragma once
// The `--set KEY=VALUE` option of every command that reads a case, a controller or a plant
// (run, reproduce, sweep, identify, readings, export; armbench-rt's is hw/src/rt_overrides.hpp): repeatable, one
// KEY=VALUE per occurrence (so `--set a=1 case.yaml` never swallows the case file). The keys and their meaning:
// experiment/overrides.hpp.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace armbench::app {

inline CLI::Option* add_set_option(CLI::App* cmd, std::vector<std::string>& sets) {
  return cmd
      ->add_option("--set", sets,
                   "KEY=VALUE, repeatable: override a case key (seed, trajectory.period_s), a controller "
                   "parameter (controllers.sofc.gamma, parameters.sofc.varsigma for all) or a plant one "
                   "(plant.friction, plant.actuators.J3.motor.kt); validated like the file")
      ->allow_extra_args(false);
}

}  // namespace armbench::app
