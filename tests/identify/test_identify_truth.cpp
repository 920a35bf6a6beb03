// Synthetic truth: six known parameters of the committed model are perturbed (two rotor
// inertias, a resistance, a motor friction level, the slide's screw lead, an amplifier mode),
// `armbench run` records Case 1 under PID on that model, and `armbench identify` fits the nominal
// model to the recording. Every parameter the report's identifiability table calls determined
// must come back within 5 %, the mode must be found, and the identified model file must load.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "identify_fixtures.hpp"

namespace {
using namespace armbench;
using namespace armbench::identify::testing;

int run_cli(const std::string& args, const std::filesystem::path& dir) {
  const std::string cmd = std::string(ARMBENCH_EXE) + " " + args + " > '" + (dir / "stdout.txt").string() + "' 2> '" +
                          (dir / "stderr.txt").string() + "'";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& f) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(read_text(f));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

struct Truth {
  std::string name;
  double value;
};

TEST(IdentifyTruth, RecoversThePerturbedModelFromARecordedRun) {
  const auto dir = scratch("truth");
  model::ActuatorSet truth = nominal_actuators();
  truth[1].rotor_inertia = 1.6e-5;           // J2, nominal 2.1e-5
  truth[2].rotor_inertia = 1.4e-5;           // J3, nominal 2.1e-5
  truth[2].resistance = 3.3;                 // J3, nominal 2.9
  truth[3].motor_friction.coulomb = 0.0095;  // J4 friction level, nominal 0.011
  truth[3].motor_friction.breakaway = 0.0095 * 1.3;
  truth[0].screw_lead = 0.0105;                              // slide lead, nominal 10 mm
  truth[4].amplifier_mode = model::AmplifierMode::Velocity;  // J5, nominal voltage
  write_text(dir / "truth.actuators.yaml", model::actuator_yaml(truth, {"the perturbed truth"}));
  write_text(dir / "truth_case1.yaml", case_text("case1", dir / "truth.actuators.yaml"));
  write_text(dir / "case1.yaml", case_text("case1"));
  ASSERT_EQ(run_cli("run '" + (dir / "truth_case1.yaml").string() + "' --controllers pid --cycles 1 --out '" +
                        (dir / "recorded").string() + "' --quiet --no-render",
                    dir),
            0)
      << read_text(dir / "stderr.txt");

  // Weights 1 / (one encoder count)^2: the objective is in counts^2 (resolutions: models/README.md).
  write_text(dir / "spec.yaml", R"(parameters:
  - {name: J2 inertia, keys: [plant.actuators.J2.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: log}
  - {name: J3 inertia, keys: [plant.actuators.J3.motor.rotor_inertia], bounds: [1.0e-5, 3.0e-5], scale: log}
  - {name: J3 resistance, keys: [plant.actuators.J3.motor.resistance], bounds: [2.0, 4.5], scale: log}
  - name: J4 friction
    keys: [plant.actuators.J4.friction.motor.coulomb, plant.actuators.J4.friction.motor.breakaway]
    tie: proportional
    bounds: [0.006, 0.016]
  - {name: slide lead, keys: [plant.actuators.J1.transmission.screw_lead], bounds: [0.008, 0.012]}
  - {name: J5 mode, keys: [plant.actuators.J5.amplifier.mode], choices: [voltage, velocity]}
experiments:
  - {name: c1, case: case1.yaml, controller: pid, cycles: 1}
targets:
  - kind: timeseries
    experiment: c1
    file: recorded/timeseries_pid_c1.csv
    channels: {J1_err: 1.6e5, J2_err: 2.3e5, J3_err: 6.4e5, J4_err: 2.8e5, J5_err: 1.34e5}
optimizer: {seed: 1, design: 12, starts: 1, local: bobyqa, local_evaluations: 70}
identifiability: {relative_change: 0.05, min_increase: 1.0}
)");
  ASSERT_EQ(
      run_cli("identify '" + (dir / "spec.yaml").string() + "' --out '" + (dir / "identified").string() + "'", dir), 0)
      << read_text(dir / "stderr.txt");

  const std::map<std::string, double> expected = {{"J2 inertia", 1.6e-5},
                                                  {"J3 inertia", 1.4e-5},
                                                  {"J3 resistance", 3.3},
                                                  {"J4 friction", 0.0095},
                                                  {"slide lead", 0.0105}};
  const auto rows = read_csv(dir / "identified/parameters.csv");
  ASSERT_EQ(rows[0][6], "result");
  int determined = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const auto& row = rows[r];
    if (row[0] == "J5 mode") {
      EXPECT_EQ(row[6], "velocity") << "the amplifier mode of J5";
      continue;
    }
    const double result = std::stod(row[6]), want = expected.at(row[0]);
    std::cout << row[0] << ": " << result << " (truth " << want << ", determined " << row[8] << ")\n";
    if (row[8] != "yes") continue;
    ++determined;
    EXPECT_NEAR(result / want, 1.0, 0.05) << row[0];
  }
  EXPECT_GE(determined, 3) << read_text(dir / "identified/report.md");
  // The identified model is a complete model file: a run loads it.
  write_text(dir / "fitted_case1.yaml", case_text("case1", dir / "identified/model.actuators.yaml"));
  EXPECT_EQ(run_cli("run '" + (dir / "fitted_case1.yaml").string() + "' --controllers pid --cycles 1 --out '" +
                        (dir / "refit").string() + "' --quiet --no-render",
                    dir),
            0)
      << read_text(dir / "stderr.txt");
  EXPECT_TRUE(std::filesystem::exists(dir / "identified/fit_series_1.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "identified.checkpoint")) << "removed after success";
}

}  // namespace

namespace {

// A killed identification, run again with the same command, resumes from its checkpoint and ends
// with the same files as a run that was never interrupted.
TEST(IdentifyResume, AKilledRunResumesToTheSameResult) {
  const auto dir = scratch("resume");
  const std::string spec = (source_dir() / "experiments/identify/j3_drive.yaml").string();
  ASSERT_EQ(run_cli("identify '" + spec + "' --quiet --out '" + (dir / "whole").string() + "'", dir), 0)
      << read_text(dir / "stderr.txt");
  // Start, wait for the first checkpoint (after the design batch), kill -9 this process by its id.
  const std::string out = (dir / "killed").string();
  std::string script = "'";
  script.append(ARMBENCH_EXE).append("' identify '").append(spec).append("' --quiet --out '").append(out);
  script.append("' & pid=$!; for i in $(seq 1 600); do [ -f '").append(out);
  script.append(".checkpoint' ] && break; sleep 0.05; done; kill -9 $pid; wait $pid; true");
  write_text(dir / "kill.sh", script + "\n");
  ASSERT_EQ(std::system(("sh '" + (dir / "kill.sh").string() + "' > /dev/null 2>&1").c_str()), 0);
  ASSERT_TRUE(std::filesystem::exists(out + ".checkpoint")) << "no checkpoint was written";
  ASSERT_FALSE(std::filesystem::exists(out)) << "a killed identification leaves no output directory";
  ASSERT_EQ(run_cli("identify '" + spec + "' --out '" + out + "'", dir), 0) << read_text(dir / "stderr.txt");
  EXPECT_NE(read_text(dir / "stderr.txt").find("resuming"), std::string::npos) << read_text(dir / "stderr.txt");
  for (const char* f : {"model.actuators.yaml", "parameters.csv", "history.csv", "fit.csv", "sensitivity.csv",
                        "combinations.csv", "fit_series_1.csv"})
    EXPECT_EQ(read_text(dir / "killed" / f), read_text(dir / "whole" / f)) << f;
}

}  // namespace
