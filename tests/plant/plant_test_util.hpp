#pragma once
// Shared fixtures of the plant tests: the shipped model files.
#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"

namespace armbench::plant_test {

inline const model::RobotModel& rvm1() {
  static const model::RobotModel m = model::load_urdf(ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf");
  return m;
}
inline const model::ActuatorSet& rvm1_actuators() {
  static const model::ActuatorSet a = model::load_actuators(ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml");
  return a;
}

}  // namespace armbench::plant_test
