// Diagnostic (not a ctest): runs one controller kind on the Bullet plant on Case-1-like sines
// (J1 40 mm, J2..J5 15/15/10/15 deg, 4 s, from q0 = (0 mm, 0, 40, -20, -20, 0) deg) for a few
// cycles and prints per-joint RMS errors, to see how the FLC scaling reads behave on the plant.
//   control_plant_probe <kind> [universe_limit=1] [ec_per_second=0] [cycles=5]
// With ec_per_second=1 the paper's beta^2 values apply to ec in mm/s or deg/s.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "control/controller_factory.hpp"
#include "plant/robot_plant.hpp"

using namespace armbench;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <flc|sofc|sfrbfnc|pid|hfnc> [universe_limit] [ec_per_second 0|1] [cycles]\n",
                 argv[0]);
    return 2;
  }
  const auto kind = control::parse_controller_kind(argv[1]);
  if (!kind) {
    std::fprintf(stderr, "unknown controller '%s'\n", argv[1]);
    return 2;
  }
  control::ControllerConfig cfg;
  cfg.kind = *kind;
  cfg.flc.universe_limit = argc > 2 ? std::atof(argv[2]) : 1.0;
  cfg.sofc.consequent_limit = cfg.flc.universe_limit;
  cfg.flc.error_change_per_second = argc > 3 && std::atoi(argv[3]) != 0;
  const int cycles = argc > 4 ? std::atoi(argv[4]) : 5;
  auto controller = control::make_controller(cfg);
  auto plant = plant::RobotPlant::from_files(ARMBENCH_MODELS_DIR "/rvm1_slide.urdf",
                                             ARMBENCH_MODELS_DIR "/rvm1_slide.actuators.yaml", plant::PlantOptions{});
  const std::array<double, 6> q0 = {0, 0, 40, -20, -20, 0}, amplitude = {40, 15, 15, 10, 15, 0};
  const int samples = 900;  // 4 s of motion + 0.5 s hold at 200 Hz
  for (int cycle = 0; cycle < cycles; ++cycle) {
    plant.reset(q0);
    controller->reset();
    std::array<double, 6> r{}, y{}, u{};
    std::array<double, 6> sum2{};
    for (int k = 0; k < samples; ++k) {
      const double t = std::min(k * 0.005, 4.0);
      for (int i = 0; i < 6; ++i) r[i] = q0[i] + amplitude[i] * std::sin(2.0 * std::numbers::pi * t / 4.0);
      plant.measured_positions(y);
      controller->update(k, r, y, u);
      plant.set_voltage(u);
      plant.advance(0.005);
      for (int i = 0; i < 6; ++i) sum2[i] += (r[i] - y[i]) * (r[i] - y[i]);
    }
    std::printf("%s cycle %d RMS J1..J6:", argv[1], cycle + 1);
    for (int i = 0; i < 6; ++i) std::printf(" %.4f", std::sqrt(sum2[i] / samples));
    std::printf("  fault: %s\n", std::string(control::to_string(controller->fault().code)).c_str());
  }
  return 0;
}
