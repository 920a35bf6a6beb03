#pragma once
// armbench-rt --telemetry --telemetry-hold: after its run, armbench-rt keeps serving, every output
// at 0 V, and a client's POST /api/run becomes the next run of the same case and controller with
// the parameters it names. One run at a time; nothing changes while a run goes.
//
// Inputs : offer(): the JSON body of POST /api/run, {"parameters": {"sofc.gamma": [0.7, ...], ...}}
//          (schema keys of the controller schema, docs/parameters.md; case-wide, as armbench serve;
//          no other field), from the server thread. wait(): from the main thread, between runs.
// Checks : before a run is accepted, on the server thread, with no run going: the case read with
//          the overrides "parameters.<key>=<value>" (experiment/overrides.hpp: the schema's bounds
//          and every rule of the case file), and the next output directory <out>-2, <out>-3, ...
//          against the --out policy (it must not exist).
// Answers: 200 {"out": dir}; 400 naming the field (bad JSON, unknown field, a value the case
//          reader refuses); 409 while a run goes ("a hardware run is in progress: parameters
//          change only between runs, with every output at 0 V") or when the directory is taken.
#include <condition_variable>
#include <csignal>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "experiment/overrides.hpp"

namespace armbench::hw {

struct RtRunOptions;
class RtTelemetry;

inline constexpr const char* kRunInProgress =
    "a hardware run is in progress: parameters change only between runs, with every output at 0 V";

/// An answer other than 200: the HTTP status, the message and the field it is about.
class RunRefused : public std::runtime_error {
 public:
  RunRefused(int status, std::string field, const std::string& message)
      : std::runtime_error(message), status_(status), field_(std::move(field)) {}
  int status() const noexcept { return status_; }
  const std::string& field() const noexcept { return field_; }

 private:
  int status_;
  std::string field_;
};

struct NextRun {
  experiment::Overrides overrides;
  std::filesystem::path out;
};

class NextRunGate {
 public:
  /// `case_file`, `out`, `base`: the first run's (base: its --set of the case, applied first, as
  /// the run will); the next runs go to <out>-2, <out>-3, ...
  NextRunGate(std::filesystem::path case_file, std::filesystem::path out, experiment::Overrides base = {})
      : case_file_(std::move(case_file)), out_(std::move(out)), base_(std::move(base)) {}

  /// Server thread. Returns {"out": dir} or throws RunRefused.
  nlohmann::json offer(const nlohmann::json& body);
  /// Main thread, between runs: the next run, or nullopt once `stop` is set.
  std::optional<NextRun> wait(const volatile std::sig_atomic_t& stop);
  /// Main thread: the run taken by wait() has ended (every output at 0 V).
  void run_ended();
  bool busy() const;

 private:
  std::filesystem::path case_file_, out_;
  experiment::Overrides base_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<NextRun> pending_;
  bool busy_ = true;  // the first run is the command line's
  int serial_ = 1;
};

/// After the first run: runs what clients ask for, one at a time, until a stop signal. A run that
/// ends with a card error or an output not at 0 V ends the hold (its code is returned); bad input
/// of a run (start pose, learned state) is reported on the run status and the hold goes on.
int hold_for_runs(const RtRunOptions& first, RtTelemetry& live, NextRunGate& gate, int code,
                  const volatile std::sig_atomic_t& stop, std::ostream& err);

}  // namespace armbench::hw
