#pragma once
// One objective evaluation: the spec's experiments run on a plant with the candidate's parameter
// values, in process (one plant and one controller per experiment, built for this evaluation),
// and the residuals of every target.
//
// Inputs : the spec; a candidate (the value of every FitParameter, ParameterSpace::values()).
// Outputs: Evaluation: the residual vector r (objective = sum r^2), per target our value
//          (metric targets: the metric; time series: the RMS of ours - recorded per channel), and
//          on request the simulated cycles the targets compare against.
//   time series : r_k = sqrt(w / K) (ours(k) - recorded(k)) per channel, K recorded samples
//   metric      : r = sqrt(w) ln(ours / published)
// A candidate the schemas reject (e.g. breakaway < coulomb), a simulation that throws or yields
// a non-finite number is a penalised evaluation (objective kPenalty, never NaN, never a crash).
// Thread-safe: evaluate() is const and shares nothing mutable, so one Evaluator serves every
// thread and a candidate's result does not depend on which thread ran it.
#include <string>
#include <vector>

#include "experiment/cycle_record.hpp"
#include "identify/identify_spec.hpp"
#include "identify/plant_keys.hpp"

namespace armbench::identify {

inline constexpr double kPenalty = 1e6;

struct TargetFit {
  double ours = 0.0;                ///< metric targets
  std::vector<double> channel_rms;  ///< time series: RMS(ours - recorded) per channel
};

struct Evaluation {
  bool valid = false;
  std::string failure;  ///< why it was penalised
  double objective = kPenalty;
  std::vector<double> residuals;
  std::vector<TargetFit> targets;
  std::vector<experiment::CycleRecord> records;  ///< per target, when asked for
};

class Evaluator {
 public:
  explicit Evaluator(const IdentifySpec& spec);

  Evaluation evaluate(const std::vector<double>& values, bool keep_records = false) const;
  /// The plant of experiment `x` with the candidate's values applied (bounds-checked).
  PlantValues plant_values(const std::vector<double>& values, std::size_t x) const;
  const IdentifySpec& spec() const { return *spec_; }

 private:
  void run_experiments(const std::vector<double>& values, std::vector<experiment::CycleRecord>& per_target) const;
  void residuals_of(std::size_t t, const experiment::CycleRecord& rec, Evaluation& e) const;
  const IdentifySpec* spec_;
  std::vector<bool> needed_;                ///< experiment runs (a target or a later chain needs it)
  std::vector<std::string> initial_state_;  ///< initial_state_file contents per experiment
};

}  // namespace armbench::identify
