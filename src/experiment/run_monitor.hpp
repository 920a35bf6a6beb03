#pragma once
// A live view of a simulator run while it goes on (armbench serve's dashboard), and the way to
// stop it mid-run.
//
// Inputs : set as RunOptions::monitor (case_runner.hpp); called from the job threads of
//          run_case (one per controller), so an implementation is thread-safe.
// Calls  : on_sample(rec) after sample k of a cycle is recorded (rec holds samples 0..k of the
//          cycle in progress; rec.controller and rec.cycle say whose), and returns false to stop
//          the run: the cycle in progress is dropped, every completed cycle is written as
//          `armbench run` writes it. The monitor may block in it (pacing to real time, pause):
//          the simulation waits, nothing else does. on_cycle(...) after each completed cycle,
//          with that cycle's metrics rows (metrics.hpp).
// Never  : throws into the runner (an exception in a job fails the run like a simulation error).
#include <cstddef>
#include <string>
#include <vector>

#include "experiment/cycle_record.hpp"
#include "experiment/metrics.hpp"

namespace armbench::experiment {

class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  /// `samples_per_cycle`: the reference's length (rec.size() reaches it at the cycle's end).
  virtual bool on_sample(const CycleRecord& rec, std::size_t samples_per_cycle) = 0;
  virtual void on_cycle(const CycleRecord& rec, const std::vector<MetricsRow>& rows) = 0;
};

}  // namespace armbench::experiment
