#pragma once
// Helpers of the hardware-in-the-loop tests: run armbench-rt (and armbench) as processes against
// the virtual card, write the virtual card's config, read its D/A write log.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace armbench::hw::testing {

namespace fs = std::filesystem;

struct LogEntry {
  double t = 0;
  std::string event;
  int channel = -1;
  double requested = 0, applied = 0;
};

inline std::vector<LogEntry> read_card_log(const fs::path& file) {
  std::vector<LogEntry> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    LogEntry e;
    std::string field;
    std::getline(s, field, ',');
    e.t = std::stod(field);
    std::getline(s, e.event, ',');
    std::getline(s, field, ',');
    e.channel = std::stoi(field);
    std::getline(s, field, ',');
    e.requested = std::stod(field);
    std::getline(s, field, ',');
    e.applied = std::stod(field);
    out.push_back(e);
  }
  return out;
}

inline std::size_t count_writes(const std::vector<LogEntry>& log) {
  std::size_t n = 0;
  for (const LogEntry& e : log) n += e.event == "write";
  return n;
}

/// Runs `command` through the shell with `env` prepended; returns the exit status (or -1).
inline int run_command(const std::string& env, const std::string& command, const fs::path& output) {
  const std::string full = env + " " + command + " > '" + output.string() + "' 2>&1";
  const int status = std::system(full.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// How many real-time runs a comparison with the simulator makes at most before it gives up: a run
/// in which this shared VM stalled the loop past a period (an overrun; 10-20 ms stalls under
/// SCHED_FIFO are seen now and then) is a different experiment from the simulated one, so it is set
/// aside (kept, renamed) and made again, and the comparison is judged on the first run without one.
inline constexpr int kRealTimeAttempts = 3;

/// The value of "overruns: N" in a run.txt of armbench-rt; -1 when the line is missing.
inline int run_overruns(const fs::path& run_txt) {
  std::stringstream in(slurp(run_txt));
  for (std::string line; std::getline(in, line);)
    if (line.rfind("overruns: ", 0) == 0) return std::stoi(line.substr(10));
  return -1;
}

/// Runs `command` (armbench-rt with `--out out` in it, its output to `output`) until a run has no
/// overrun, at most kRealTimeAttempts times; a run that overran is renamed out_overran_<n>. `log`
/// holds each run's exit, output and overrun count; `ok` is false when a run failed, wrote no
/// overruns line, or every run overran.
struct RealTimeRun {
  bool ok = false;
  std::string log;
};
inline RealTimeRun run_until_no_overrun(const std::string& env, const std::string& command, const fs::path& out,
                                        const fs::path& output) {
  RealTimeRun r;
  for (int attempt = 1; attempt <= kRealTimeAttempts; ++attempt) {
    const int code = run_command(env, command, output);
    r.log += "real-time run " + std::to_string(attempt) + ": exit " + std::to_string(code) + "\n" + slurp(output);
    if (code != 0) return r;
    const int overruns = run_overruns(out / "run.txt");
    r.log += "overruns: " + std::to_string(overruns) + "\n";
    if (overruns < 0) return r;
    if (overruns == 0) {
      r.ok = true;
      return r;
    }
    if (attempt < kRealTimeAttempts) fs::rename(out, out.string() + "_overran_" + std::to_string(attempt));
  }
  return r;
}

/// A fresh scratch directory for one test.
inline fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(ARMBENCH_TEST_SCRATCH) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace armbench::hw::testing
