// Identification from a real-time run: the virtual PCI-8136 is given a plant whose J2 and J3
// drives differ from the committed model (rotor inertias, J3 resistance), armbench-rt runs Case 1
// under PID on it in real time, and `armbench identify` fits the nominal model to the run's
// timeseries CSV. The identified values must recover the card's plant.
//
// Tolerance: 10 % on every parameter the report calls determined (the synthetic truth test, whose
// recording is a simulation, holds 5 %). The real-time run differs from a simulation of the same
// plant by its wake-up jitter, the execution time between read and write and the few milliseconds
// at 0 V between the card's power-up and the first cycle (test_hil_case2.cpp), and those errors
// enter the fit. Measured on this shared 2-core machine under a load average of 8-10 (period
// jitter p99 1.9-5.0 ms on the 5 ms period), six runs: J2 inertia +0.7..+5.2 %, J3 inertia
// -4.8..+1.1 %, J3 resistance -3.2..-0.06 %, all three determined every time; worst 5.2 %.
// Re-measured on 2 idle cores, twelve runs: worst +2.4 %.
//
// The fit assumes the 200 Hz experiment the case describes. A run in which the machine stalled the
// loop past a period (an overrun in run.txt: seen once in a CI run, a single 18.5 ms stall under
// SCHED_FIFO, after which J2's inertia came out -11.6 %) is a different experiment, so such a run is
// set aside and made again, at most kRealTimeAttempts times in all (hil_support.hpp); the fit is judged on the first
// run without an overrun, and the test fails when no attempt gives one.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <map>
#include <sstream>

#include "hil_support.hpp"
#include "model/actuator_model.hpp"
#include "model/actuator_writer.hpp"

namespace armbench::hw::testing {
namespace {

std::vector<std::string> csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

// The first reference sample of a timeseries CSV: the pose the robot must rest at to start.
std::string start_pose(const fs::path& csv) {
  std::stringstream in(slurp(csv));
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  const auto h = csv_line(header), v = csv_line(first);
  std::string pose = "[";
  for (int j = 1; j <= 6; ++j) {
    std::string column = "J";
    column.append(std::to_string(j)).append(j == 1 ? "_ref_mm" : "_ref_deg");  // results_format.hpp: units in the names
    for (std::size_t c = 0; c < h.size(); ++c)
      if (h[c] == column) pose.append(j > 1 ? ", " : "").append(v[c]);
  }
  return pose + "]";
}

TEST(HilIdentify, AModelFittedToARealTimeRunRecoversTheCardsPlant) {
  const fs::path root = scratch("hil_identify_" + std::to_string(getpid()));
  const fs::path o = root / "output.txt";
  model::ActuatorSet truth = model::load_actuators(ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml");
  truth[1].rotor_inertia = 1.6e-5;  // J2, nominal 2.1e-5
  truth[2].rotor_inertia = 1.4e-5;  // J3, nominal 2.1e-5
  truth[2].resistance = 3.3;        // J3, nominal 2.9
  std::ofstream(root / "card.actuators.yaml") << model::actuator_yaml(truth, {"the virtual card's plant"});

  // The start pose, from a simulator run of the same case (the card's robot rests there).
  const std::string case1 = ARMBENCH_SOURCE_DIR "/experiments/case1.yaml";
  ASSERT_EQ(run_command("",
                        std::string("'") + ARMBENCH_EXE + "' run '" + case1 + "' --controllers pid --cycles 1 --out '" +
                            (root / "sim").string() + "' --quiet --no-render",
                        o),
            0)
      << slurp(o);
  std::ofstream(root / "card.yaml") << "urdf: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf\n"
                                    << "actuators: " << (root / "card.actuators.yaml").string() << "\n"
                                    << "initial_position: " << start_pose(root / "sim/timeseries_pid_c1.csv") << "\n";
  {  // The shipped rt.yaml with the overrun watchdog relaxed for this shared, non-RT machine.
    std::ifstream in(ARMBENCH_SOURCE_DIR "/hw/config/rt.yaml");
    std::ofstream cfg(root / "rt.yaml");
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("max_consecutive_overruns:", 0) == 0) line = "max_consecutive_overruns: 100";
      if (line.rfind("actuators: ../../models/", 0) == 0)
        line = "actuators: " ARMBENCH_SOURCE_DIR "/models/" + line.substr(24);
      cfg << line << "\n";
    }
  }
  const std::string env = "ARMBENCH_VPCI8136_CONFIG='" + (root / "card.yaml").string() + "'";
  const RealTimeRun run =
      run_until_no_overrun(env,
                           std::string("'") + ARMBENCH_RT_EXE + "' --config '" + (root / "rt.yaml").string() + "' '" +
                               case1 + "' --controller pid --fresh --quiet --out '" + (root / "hil").string() + "'",
                           root / "hil", o);
  std::printf("%s", run.log.c_str());
  ASSERT_TRUE(run.ok) << "no real-time run without an overrun, or a run failed";

  std::ofstream(root / "spec.yaml")
      << "parameters:\n"
         "  - {name: J2 inertia, keys: [plant.actuators.J2.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: "
         "log}\n"
         "  - {name: J3 inertia, keys: [plant.actuators.J3.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: "
         "log}\n"
         "  - {name: J3 resistance, keys: [plant.actuators.J3.motor.resistance], bounds: [2.0, 4.5], scale: log}\n"
         "experiments:\n"
         "  - {name: c1, case: " +
             case1 +
             ", controller: pid, cycles: 1}\n"
             "targets:\n"
             "  - {kind: timeseries, experiment: c1, file: hil/timeseries_pid_c1.csv, channels: {J2_err: 2.3e5, "
             "J3_err: 6.4e5}}\n"
             "optimizer: {seed: 1, design: 8, starts: 1, local_evaluations: 50}\n"
             "identifiability: {relative_change: 0.05, min_increase: 1.0}\n";
  ASSERT_EQ(run_command("",
                        std::string("'") + ARMBENCH_EXE + "' identify '" + (root / "spec.yaml").string() +
                            "' --quiet --out '" + (root / "identified").string() + "'",
                        o),
            0)
      << slurp(o);

  const std::map<std::string, double> expected = {
      {"J2 inertia", 1.6e-5}, {"J3 inertia", 1.4e-5}, {"J3 resistance", 3.3}};
  std::stringstream rows(slurp(root / "identified/parameters.csv"));
  std::string line;
  std::getline(rows, line);
  int determined = 0;
  while (std::getline(rows, line)) {
    const auto c = csv_line(line);
    const double result = std::stod(c[6]), want = expected.at(c[0]);
    std::printf("[ hil fit ] %-14s %.6g (card %.6g, %+.2f %%, determined %s)\n", c[0].c_str(), result, want,
                100.0 * (result / want - 1.0), c[8].c_str());
    if (c[8] != "yes") continue;
    ++determined;
    EXPECT_NEAR(result / want, 1.0, 0.10) << c[0] << "\n" << slurp(root / "identified/report.md");
  }
  EXPECT_GE(determined, 2) << slurp(root / "identified/report.md");
}

}  // namespace
}  // namespace armbench::hw::testing
