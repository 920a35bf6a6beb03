#pragma once
// One learning cycle of one controller on the simulated robot.
//
// Inputs : a plant (plant::RobotPlant), a controller (its learned state carried by the caller),
//          the reference table, the cycle index.
// Loop   : plant.reset(theta_r(0)) (at rest, backlash centred), controller.reset() (keeps what
//          was learned); then for every control sample k = 0..K:
//            theta_y(k) = plant.measured_positions()       (encoder-quantized, mm/deg)
//            u(k)       = controller.update(k, theta_r(k), theta_y(k))
//            plant.set_voltage(u(k)); plant.advance(1 / control_rate)   (zero-order hold)
// Output : CycleRecord (reference, measured, command and its fuzzy/network parts; for workspace
//          cases the tool point of the reference path and of the measured joints, mm).
#include <functional>
#include <stdexcept>
#include <string>

#include "control/controller.hpp"
#include "experiment/cycle_record.hpp"
#include "experiment/reference.hpp"
#include "plant/robot_plant.hpp"

namespace armbench::experiment {

/// Thrown by run_cycle when a joint leaves any physical range (non-finite or beyond 1e4 mm/deg).
class SimulationDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Called after the controller's update of sample k (for tools that read its internals).
using SampleObserver = std::function<void(std::size_t k)>;
/// Called after sample k is recorded, with the record so far; false stops the cycle there (the
/// returned record is then shorter than the reference: a live view's stop, run_monitor.hpp).
using RecordObserver = std::function<bool(const CycleRecord& so_far)>;

CycleRecord run_cycle(plant::RobotPlant& plant, control::Controller& controller, const ReferenceTable& ref,
                      const std::string& controller_name, int cycle, const SampleObserver& observer = {},
                      const RecordObserver& live = {});

/// "bullet <btGetVersion()>" for the manifest.
std::string bullet_runtime_version();

}  // namespace armbench::experiment
