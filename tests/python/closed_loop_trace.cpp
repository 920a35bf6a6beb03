// The C++ side of the Python bit-identity test (test_controller.py): a case's controller closing
// the loop on the case's plant for N samples, as experiment::run_cycle does (measure, update, hold
// the command for one control period), printing every sample's command as exact hex floats.
//
// Usage  : closed_loop_trace CASE_YAML CONTROLLER SAMPLES
// Output : one line per sample, "k u1 ... u6" with each u printed by %a (bit-exact); exit 2 with a
//          message on a bad case or controller name.
#include <cstdio>
#include <exception>
#include <string>

#include "control/controller_factory.hpp"
#include "experiment/case_config.hpp"
#include "experiment/reference.hpp"
#include "plant/robot_plant.hpp"

int main(int argc, char** argv) {
  using namespace armbench;
  if (argc != 4) {
    std::fprintf(stderr, "usage: closed_loop_trace CASE_YAML CONTROLLER SAMPLES\n");
    return 1;
  }
  try {
    const experiment::CaseConfig cfg = experiment::load_case(argv[1]);
    const experiment::ControllerRun* run = cfg.find(argv[2]);
    if (run == nullptr) throw std::runtime_error(std::string("no controller ") + argv[2] + " in the case");
    const model::RobotModel robot = model::load_urdf(cfg.urdf.string());
    const model::ActuatorSet actuators = model::load_actuators(cfg.actuators.string());
    const experiment::ReferenceTable ref = experiment::make_reference(cfg, experiment::joint_limits_from_model(robot));
    plant::PlantOptions options = cfg.plant;
    options.noise_seed = cfg.seed;
    plant::RobotPlant plant(robot, actuators, options);
    auto controller = control::make_controller(run->config);
    plant.reset(ref.joints.front());
    controller->reset();
    const std::size_t samples = std::min<std::size_t>(std::stoul(argv[3]), ref.size());
    experiment::JointSample measured{}, command{};
    for (std::size_t k = 0; k < samples; ++k) {
      plant.measured_positions(measured);
      controller->update(static_cast<std::int64_t>(k), ref.joints[k], measured, command);
      std::printf("%zu", k);
      for (double u : command) std::printf(" %a", u);
      std::printf("\n");
      plant.set_voltage(command);
      plant.advance(cfg.sample_period());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "closed_loop_trace: %s\n", e.what());
    return 2;
  }
}
