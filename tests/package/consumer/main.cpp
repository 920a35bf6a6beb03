// The out-of-tree consumer of tests/package: closes a PID loop of the installed controller core on
// the installed plant for 2 s (200 Hz, 10 physics steps a sample) and checks the case runner's
// input validation on a case file. Prints "settled <error>" and exits 0 when the J3 step of 5 deg
// is tracked to within 0.5 deg; exits 1 otherwise.
//
// Usage: consumer MODELS_DIR CASE_YAML
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <control/controller_factory.hpp>
#include <experiment/case_config.hpp>
#include <experiment/case_runner.hpp>
#include <plant/robot_plant.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer MODELS_DIR CASE_YAML\n");
    return 1;
  }
  using namespace armbench;
  try {
    const std::string models = argv[1];
    plant::RobotPlant robot =
        plant::RobotPlant::from_files(models + "/rvm1_slide.urdf", models + "/rvm1_slide.actuators.yaml", {});
    std::vector<double> q0 = {0, 0, 30, -60, 0, 0}, ref = q0, meas(6), u(6);
    ref[2] += 5.0;
    robot.reset(q0);
    control::ControllerConfig cfg;
    cfg.kind = control::ControllerKind::Pid;
    auto controller = control::make_controller(cfg);
    for (int k = 0; k < 400; ++k) {
      robot.measured_positions(meas);
      controller->update(k, ref, meas, u);
      robot.set_voltage(u);
      for (int s = 0; s < 10; ++s) robot.step();
    }
    robot.measured_positions(meas);
    experiment::validate_case_inputs(experiment::load_case(argv[2]));
    const double error = std::abs(ref[2] - meas[2]);
    std::printf("settled %.4f deg\n", error);
    return error < 0.5 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
