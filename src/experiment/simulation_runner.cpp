#include "experiment/simulation_runner.hpp"

#include <LinearMath/btScalar.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace armbench::experiment {

namespace {

// Divergence guard: a measured joint beyond this (mm for J1, deg for J2..J6; the joint ranges are
// within +-1000) or non-finite means the physics blew up (e.g. an absurd mass or stiffness in the
// model files); the run stops with an error instead of writing numbers of an exploded simulation.
constexpr double kDivergedJointValue = 1e4;

void check_not_diverged(const JointSample& measured, double t, const std::string& controller, int cycle) {
  for (std::size_t j = 0; j < measured.size(); ++j) {
    if (std::isfinite(measured[j]) && std::abs(measured[j]) <= kDivergedJointValue) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "the simulation diverged: joint J%zu = %.6g %s at t = %.4f s (controller %s, cycle %d); "
                  "check the masses, inertias and stiffnesses of the model files",
                  j + 1, measured[j], j == 0 ? "mm" : "deg", t, controller.c_str(), cycle);
    throw SimulationDiverged(buf);
  }
}

}  // namespace

CycleRecord run_cycle(plant::RobotPlant& plant, control::Controller& controller, const ReferenceTable& ref,
                      const std::string& controller_name, int cycle, const SampleObserver& observer,
                      const RecordObserver& live) {
  CycleRecord rec;
  rec.controller = controller_name;
  rec.cycle = cycle;
  rec.cartesian = ref.cartesian;
  rec.reserve(ref.size());
  plant.reset(ref.joints.front());
  controller.reset();
  const double period = 1.0 / ref.rate_hz;
  JointSample measured{}, command{}, fuzzy{}, network{};
  for (std::size_t k = 0; k < ref.size(); ++k) {
    plant.measured_positions(measured);
    check_not_diverged(measured, ref.t[k], controller_name, cycle);
    controller.update(static_cast<std::int64_t>(k), ref.joints[k], measured, command);
    controller.last_command_parts(fuzzy, network);
    if (observer) observer(k);
    rec.t.push_back(ref.t[k]);
    rec.reference.push_back(ref.joints[k]);
    rec.measured.push_back(measured);
    rec.command.push_back(command);
    rec.fuzzy.push_back(fuzzy);
    rec.network.push_back(network);
    if (ref.cartesian) {
      rec.tool_reference.push_back(ref.tool_mm[k]);
      rec.tool_measured.push_back(tool_point_mm(measured));
    }
    if (live && !live(rec)) break;
    plant.set_voltage(command);
    plant.advance(period);
  }
  return rec;
}

std::string bullet_runtime_version() { return std::to_string(btGetVersion()); }

}  // namespace armbench::experiment
