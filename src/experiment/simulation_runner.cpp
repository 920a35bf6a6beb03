#include "experiment/simulation_runner.hpp"

#include <LinearMath/btScalar.h>

#include <array>

namespace armbench::experiment {

CycleRecord run_cycle(plant::RobotPlant& plant, control::Controller& controller, const ReferenceTable& ref,
                      const std::string& controller_name, int cycle, const SampleObserver& observer) {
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
    plant.set_voltage(command);
    plant.advance(period);
  }
  return rec;
}

std::string bullet_runtime_version() { return std::to_string(btGetVersion()); }

}  // namespace armbench::experiment
