// The virtual card's robot: the Bullet plant (plant::RobotPlant) with its actuators, friction and
// motor-shaft encoders, built from the virtual card's configuration.
#include <algorithm>
#include <cmath>

#include "common/units.hpp"
#include "plant/robot_plant.hpp"
#include "virtual_pci8136/virtual_card.hpp"

namespace armbench::hw {

namespace {

class PlantRobot final : public SimulatedRobot {
 public:
  explicit PlantRobot(const VirtualCardConfig& c)
      : plant_(plant::RobotPlant::from_files(c.urdf, c.actuators, options(c))) {
    plant_.reset(std::span<const double>(c.initial_position.data(), kCardAxes));
    for (std::size_t j = 0; j < kCardAxes; ++j) {
      const model::JointSpec& spec = plant_.model().actuated_joint(j);
      lower_[j] = units::to_controller(kJointKinds[j], spec.lower);
      upper_[j] = units::to_controller(kJointKinds[j], spec.upper);
    }
    dt_ = c.physics_dt;
    watch_current_ = c.alarm_current_limit_time > 0.0;
  }

  void set_voltage(const std::array<double, kCardAxes>& volts) override {
    plant_.set_voltage(std::span<const double>(volts.data(), kCardAxes));
  }
  void advance_steps(std::int64_t steps) override {
    for (std::int64_t i = 0; i < steps; ++i) {
      plant_.step();
      if (!watch_current_) continue;
      for (std::size_t j = 0; j < kCardAxes; ++j) {
        limited_run_[j] = plant_.motor_state(j).current_limited ? limited_run_[j] + dt_ : 0.0;
        longest_limited_ = std::max(longest_limited_, limited_run_[j]);
      }
    }
  }
  double current_limited_seconds() const override { return longest_limited_; }
  double physics_dt() const override { return dt_; }
  double time() const override { return plant_.time(); }
  std::int64_t encoder_count(std::size_t j) const override { return plant_.encoder_count(j); }
  double joint_position(std::size_t j) const override {
    return units::to_controller(kJointKinds[j], plant_.joint_state(j).q);
  }
  double range_lower(std::size_t j) const override { return lower_[j]; }
  double range_upper(std::size_t j) const override { return upper_[j]; }

 private:
  static plant::PlantOptions options(const VirtualCardConfig& c) {
    plant::PlantOptions o;
    o.physics_dt = c.physics_dt;
    o.friction = c.friction;
    o.gravity = c.gravity;
    o.encoder_noise_counts = c.encoder_noise_counts;
    return o;
  }
  plant::RobotPlant plant_;
  std::array<double, kCardAxes> lower_{}, upper_{};
  double dt_ = 5e-4;
  bool watch_current_ = false;
  std::array<double, kCardAxes> limited_run_{};
  double longest_limited_ = 0.0;
};

}  // namespace

std::unique_ptr<SimulatedRobot> make_plant_robot(const VirtualCardConfig& config) {
  return std::make_unique<PlantRobot>(config);
}

}  // namespace armbench::hw
