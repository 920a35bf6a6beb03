#pragma once
// The paper's reported numbers next to ours, the learning-cycle counts, and its claims tested.
//
// Inputs : metrics rows of Cases 1-3 (metrics.csv) and each controller's reported cycle.
// Outputs:
//   paper_results()        every number of the paper's Case 1-3 results (docs/references.md section 2;
//                          Case 1 J3 text of Fig. 7, Case 2 Figs. 8-9, Case 3 Fig. 10 and Table 3)
//   compare_with_paper()   rows (case, channel, unit, controller, metric, paper, ours, ratio ours/paper)
//   cycles_to_reasonable() "the first cycle c whose RMS error is within `tolerance` (10 %) of the
//                          best RMS of the whole run, on every channel J1..J5 simultaneously"
//                          (Case 1 long run; also given for J3 alone, the joint of the paper's Fig. 6)
//   evaluate_claims()      each of the paper's claims as pass/fail with its numbers
//   claims_csv()           kClaimsHeader (results_format.hpp): numbers as numeric columns, holds as true/false
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiment/metrics.hpp"

namespace armbench::experiment {

struct PaperValue {
  std::string case_name, channel, unit, controller;
  int cycle = 1;  ///< the paper's learning cycle the number belongs to
  double max_abs_error = 0.0, rms_error = 0.0;
};
const std::vector<PaperValue>& paper_results();
/// The paper's learning-cycle counts in Case 1 ("SOFC needs five learning cycles, SFRBFNC two").
const std::map<std::string, int>& paper_cycle_counts();

struct ComparisonRow {
  std::string case_name, channel, unit, controller, metric;
  double paper = 0.0;
  std::optional<double> ours;   ///< missing when the run lacks the controller
  std::optional<double> ratio;  ///< ours / paper
};

struct CaseRun {
  std::string case_name;
  std::vector<MetricsRow> rows;
  std::map<std::string, int> reported_cycles;
};

/// First cycle meeting the criterion; nullopt when the run has fewer than two cycles.
std::optional<int> cycles_to_reasonable(const std::vector<MetricsRow>& rows, const std::string& controller,
                                        const std::vector<std::string>& channels, double tolerance = 0.10);

std::vector<ComparisonRow> compare_with_paper(const std::vector<CaseRun>& runs);

struct ClaimResult {
  std::string id;         ///< short key, e.g. "case2.J1.max"
  std::string case_name;  ///< case1..case3
  std::string channel;    ///< J1..J5, X/Y/Z, or "J1-J5" for the cycle-count claim
  std::string metric;     ///< max_abs_error, rms_error, control_tv, cycles_to_reasonable
  std::string statement;  ///< what the paper claims
  std::string unit;       ///< of sofc / sfrbfnc: mm, deg, V or cycles
  bool holds = false;
  bool evaluated = false;                        ///< false when the numbers needed are missing
  std::optional<double> sofc, sfrbfnc;           ///< the two numbers compared
  std::optional<int> sofc_cycle, sfrbfnc_cycle;  ///< the cycle each number belongs to (cycle count: cycles run)
  std::string numbers;                           ///< the same numbers as prose, for the README and the console
};
std::vector<ClaimResult> evaluate_claims(const std::vector<CaseRun>& runs);

std::string comparison_csv(const std::vector<ComparisonRow>& rows);
std::string claims_csv(const std::vector<ClaimResult>& claims);
/// Markdown tables (comparison, cycle counts, claims) for results/README.md.
std::string comparison_markdown(const std::vector<CaseRun>& runs, const std::vector<ComparisonRow>& rows,
                                const std::vector<ClaimResult>& claims);

}  // namespace armbench::experiment
