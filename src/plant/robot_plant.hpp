#pragma once
// The simulated RV-M1 on its slide: a Bullet btMultiBody (built from the URDF model) driven by six
// DC-servo drive trains, observed through motor-shaft encoders.
//
// Inputs : set_voltage(): six command voltages (V), zero-order hold until the next call;
//          optionally set_external_torque(): six joint forces/torques (N, N m) added at the joints
//          (disturbances, tests; the only drive when PlantOptions::actuators is false).
// State  : link positions/velocities (Bullet), per joint motor angle, speed and current.
// Outputs: measured_positions(): encoder-quantized joint positions in controller units (mm, deg),
//          what a controller may see; encoder_count(): the raw x4 count a PCI-8136 counter holds;
//          read-only truth for metrics and rendering: joint_state(), motor_state(), link_frame().
// Step   : step() advances one physics_dt: drive trains (saturation -> amplifier -> motor ->
//          backlash transmission) give link torques that are applied, then one Bullet step.
// Units  : SI inside (m, rad); the controller boundary (reset, measured_positions) in mm / deg.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <span>
#include <string>

#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"
#include "plant/drive_train.hpp"
#include "plant/plant_options.hpp"

namespace armbench::plant {

class MultibodyWorld;

struct JointState {
  double q = 0.0;   ///< m or rad (true link position, not quantized)
  double qd = 0.0;  ///< m/s or rad/s
};

class RobotPlant {
 public:
  RobotPlant(const model::RobotModel& model, const model::ActuatorSet& actuators, const PlantOptions& options);
  ~RobotPlant();
  RobotPlant(RobotPlant&&) noexcept;
  RobotPlant& operator=(RobotPlant&&) noexcept;
  RobotPlant(const RobotPlant&) = delete;
  RobotPlant& operator=(const RobotPlant&) = delete;

  static RobotPlant from_files(const std::string& urdf, const std::string& actuators_yaml, const PlantOptions& options);

  /// At rest at q0 (6 values, mm / deg), motors aligned with the links (backlash centred),
  /// currents zero, time zero, voltages and external torques zero, noise generator re-seeded.
  /// Throws std::invalid_argument when q0 is outside the joint limits or not finite.
  void reset(std::span<const double> q0_controller);
  /// Six command voltages (V); clamped to +-command_limit inside the drive (non-finite -> 0 V).
  void set_voltage(std::span<const double> volts);
  /// Six joint forces/torques (N, N m) added at the joints every step until changed.
  void set_external_torque(std::span<const double> torques);
  void step();
  /// llround(seconds / physics_dt) steps.
  void advance(double seconds);
  double time() const { return time_; }

  /// Encoder-quantized (+ optional seeded noise) joint positions, mm / deg.
  void measured_positions(std::span<double> q_controller) const;
  /// Raw quadrature count of joint's motor encoder (zero at q = 0).
  std::int64_t encoder_count(std::size_t joint) const;
  /// Encoder counts per mm (J1) or per degree (J2..J6).
  double counts_per_unit(std::size_t joint) const;

  JointState joint_state(std::size_t joint) const;
  /// Total force/torque applied at the joint in the last step (transmission + external - joint
  /// friction when explicit), N or N m.
  double applied_joint_torque(std::size_t joint) const { return applied_[joint]; }
  MotorState motor_state(std::size_t joint) const;
  /// World frame of a URDF link (index into RobotModel::links).
  Eigen::Isometry3d link_frame(std::size_t link_index) const;
  const model::RobotModel& model() const { return model_; }
  const model::ActuatorSet& actuators() const { return actuators_; }
  const PlantOptions& options() const { return options_; }
  std::size_t step_count() const { return steps_; }

 private:
  model::RobotModel model_;
  model::ActuatorSet actuators_;
  PlantOptions options_;
  std::unique_ptr<MultibodyWorld> world_;
  std::array<DriveTrain, kNumJoints> drives_;
  std::array<double, kNumJoints> voltage_{};
  std::array<double, kNumJoints> external_{};
  std::array<double, kNumJoints> applied_{};
  std::array<double, kNumJoints> noise_{};  ///< noise of the current sample, counts (drawn per step)
  std::mt19937_64 rng_;
  double time_ = 0.0;
  std::size_t steps_ = 0;
};

}  // namespace armbench::plant
