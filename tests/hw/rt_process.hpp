#pragma once
// armbench-rt as a process on the virtual card, for the trip and safe-stop tests: the card's
// config (robot at Case 2's start pose, write log, output register file), a run to its end, a run
// in the background (to signal or kill it), the Case 2 file with the PID baseline, and the checks
// on the card's write log and its output registers.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>

#include "hil_support.hpp"
#include "virtual_pci8136/output_registers.hpp"

namespace armbench::hw::testing {

// Case 2's start pose (shared design: IK of (300, -240, 300) mm), where the virtual robot rests.
inline const char* kCase2Start = "[-430.0, 60.83, 57.84, -1.55, -56.28, 0.0]";
inline const char* kShippedConfig = ARMBENCH_SOURCE_DIR "/hw/config/rt.yaml";

/// The virtual card's config in `dir`: write log writes.csv, output registers outputs.bin, plus `extra`.
inline fs::path write_card_config(const fs::path& dir, const std::string& extra) {
  std::ofstream card(dir / "card.yaml");
  card << "urdf: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.urdf\n"
       << "actuators: " ARMBENCH_SOURCE_DIR "/models/rvm1_slide.actuators.yaml\n"
       << "initial_position: " << kCase2Start << "\n"
       << "write_log: writes.csv\n"
       << "outputs_file: outputs.bin\n"
       << extra;
  return dir / "card.yaml";
}

/// The shipped rt.yaml (its actuator path made absolute) with the two checks a stall of the test
/// machine trips relaxed: the default of these process tests.
///
/// Why: this shared machine is a VM without an RT kernel; it stalls now and then for up to about
/// 100 ms, SCHED_FIFO or not (hw/README.md, the jitter figures). During a stall the virtual card's
/// robot moves on under the last command (its plant follows the wall clock, as a real robot would)
/// while the loop's reference index stands still, so the first cycle after it sees that lag as a
/// tracking error (a 100 ms stall in Case 2 is about 35 mm on J1 against the 25 mm trip: seen as
/// `RtTrips.ACounterWrapIsNotAJump` exiting 13 under load), and the watchdog counts its missed
/// deadlines (5 in a row). A stall is then reported as the outcome of a test about something
/// else. Both checks keep the shipped values in the tests that are about them
/// (RtTrips.OverrunWatchdog, RtTrips.StuckOutputTripsAndIsReportedAsNotAtZero, and SupervisorTest
/// in test_rt_core.cpp); here the watchdog allows 100 missed deadlines (0.5 s) and the tracking
/// trips are ten times the shipped ones (250 mm on J1, 150 deg on J2..J6). Soft limits, speeds,
/// switches, alarm and read-back keep the shipped values.
inline std::string stall_tolerant_config_text() {
  std::string cfg = slurp(kShippedConfig);
  const std::string models = "actuators: ../../models/";
  cfg.replace(cfg.find(models), models.size(), "actuators: " ARMBENCH_SOURCE_DIR "/models/");
  const std::string watchdog = "max_consecutive_overruns: 5";
  cfg.replace(cfg.find(watchdog), watchdog.size(), "max_consecutive_overruns: 100");
  const std::string key = "max_tracking_error: ";
  for (std::size_t p = cfg.find(key); p != std::string::npos; p = cfg.find(key, p + key.size())) {
    const std::size_t v = p + key.size(), end = cfg.find(',', v);
    cfg.replace(v, end - v, std::to_string(std::stoi(cfg.substr(v, end - v)) * 10));
  }
  return cfg;
}

/// stall_tolerant_config_text() in a file of this test process (ctest may run tests in parallel).
inline const std::string& stall_tolerant_config() {
  static const std::string path = [] {
    const fs::path file = fs::path(ARMBENCH_TEST_SCRATCH) / ("rt_stall_tolerant_" + std::to_string(getpid()) + ".yaml");
    fs::create_directories(file.parent_path());
    std::ofstream(file) << stall_tolerant_config_text();
    return file.string();
  }();
  return path;
}

inline std::string rt_command(const fs::path& dir, const std::string& args, const std::string& hw_config) {
  return "ARMBENCH_VPCI8136_CONFIG='" + (dir / "card.yaml").string() + "' exec '" ARMBENCH_RT_EXE "' --config '" +
         hw_config + "' " + args;
}

struct RtRun {
  fs::path dir;
  int code = -1;
  std::string output;
  std::vector<LogEntry> log;
};

/// Runs armbench-rt to its end in a fresh scratch directory `name`.
inline RtRun run_rt(const std::string& name, const std::string& card_extra, const std::string& args,
                    const std::string& hw_config = stall_tolerant_config()) {
  RtRun r;
  r.dir = scratch(name);
  write_card_config(r.dir, card_extra);
  r.code = run_command("", rt_command(r.dir, args, hw_config), r.dir / "output.txt");
  r.output = slurp(r.dir / "output.txt");
  if (fs::exists(r.dir / "writes.csv")) r.log = read_card_log(r.dir / "writes.csv");
  return r;
}

/// armbench-rt started in the background in `dir` (card config already written); output in output.txt.
inline pid_t start_rt(const fs::path& dir, const std::string& args,
                      const std::string& hw_config = stall_tolerant_config()) {
  const std::string cmd = rt_command(dir, args, hw_config) + " > '" + (dir / "output.txt").string() + "' 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

struct Ended {
  bool exited = false;
  int code = -1;   ///< exit status when exited
  int signal = 0;  ///< terminating signal otherwise
};

inline Ended wait_for(pid_t pid) {
  int status = 0;
  Ended e;
  if (waitpid(pid, &status, 0) != pid) return e;
  e.exited = WIFEXITED(status);
  e.code = e.exited ? WEXITSTATUS(status) : -1;
  e.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return e;
}

/// The output registers the card left in dir/outputs.bin (std::nullopt while there is no file yet).
inline std::optional<OutputRegisterSnapshot> registers_in(const fs::path& dir) {
  try {
    return read_output_register_file((dir / "outputs.bin").string());
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

inline bool driven(const OutputRegisterSnapshot& s) {
  for (std::uint32_t n : s.nonzero_writes)
    if (n > 0) return true;
  return false;
}

/// Waits until the loop has driven the outputs (a non-zero D/A write), or the process ended, or
/// `patience` passed (a precondition, not a measurement: generous for a loaded machine).
inline bool wait_until_driving(const fs::path& dir, pid_t pid,
                               std::chrono::seconds patience = std::chrono::seconds(60)) {
  const auto until = std::chrono::steady_clock::now() + patience;
  while (std::chrono::steady_clock::now() < until) {
    if (const auto regs = registers_in(dir); regs && driven(*regs)) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// armbench-rt on Case 2 (`seconds` long) in the background in `dir` with the card config plus
/// `card_extra`, returned once it drives the outputs; -1 when it never does (it is then stopped;
/// output.txt says why).
inline pid_t start_driving(const fs::path& dir, const std::string& card_extra, double seconds = 20.0);

/// experiments/case2.yaml with the PID baseline as its only controller (the trips test the
/// supervisor, not a controller; PID needs no learned state) and the model paths made absolute.
inline fs::path trip_case() {
  std::string text = slurp(ARMBENCH_SOURCE_DIR "/experiments/case2.yaml");
  for (std::size_t p; (p = text.find("../models/")) != std::string::npos;)
    text.replace(p, 10, ARMBENCH_SOURCE_DIR "/models/");
  const std::size_t state = text.find("initial_state_from:");
  if (state != std::string::npos) text.erase(state, text.find('\n', state) - state);
  text = text.substr(0, text.find("\ncontrollers:")) + "\ncontrollers:\n  pid: {}\n";
  // One file per test process: ctest may run the tests of this file in parallel.
  const fs::path file = fs::path(ARMBENCH_TEST_SCRATCH) / ("trip_case2_" + std::to_string(getpid()) + ".yaml");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

inline std::string case2_args(const fs::path& out, double duration) {
  static const fs::path file = trip_case();
  // Built by append: GCC 12 gives a -Wrestrict false positive on a chain of operator+ here.
  std::string args = "'";
  args.append(file.string()).append("' --controller pid --quiet --duration ").append(std::to_string(duration));
  args.append(" --out '").append(out.string()).append("'");
  return args;
}

/// The index of the first of six consecutive 0 V writes covering channels 0..5, searching from `from`.
inline std::size_t zero_block(const std::vector<LogEntry>& log, std::size_t from) {
  for (std::size_t i = from; i + 6 <= log.size(); ++i) {
    bool all = true;
    for (int c = 0; c < 6; ++c) {
      const LogEntry& e = log[i + c];
      all = all && e.event == "write" && e.channel == c && e.requested == 0.0;
    }
    if (all) return i;
  }
  return log.size();
}

inline pid_t start_driving(const fs::path& dir, const std::string& card_extra, double seconds) {
  write_card_config(dir, card_extra);
  const pid_t pid = start_rt(dir, case2_args(dir / "out", seconds));
  if (pid <= 0) return -1;
  if (wait_until_driving(dir, pid)) return pid;
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

}  // namespace armbench::hw::testing
