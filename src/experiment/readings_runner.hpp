#pragma once
// `armbench readings`: every candidate reading of the paper (docs/readings.md) run on Case 1, with
// the internal-health figures of protocol step 3 (readings_health.hpp).
//
// Input : a readings file (experiments/readings.yaml), strictly:
//   base_case: case1.yaml            # relative to the readings file; its parameters are the chosen readings
//   cycles: 5                        # learning cycles per candidate
//   readings:
//     - id: R1
//       title: "error change unit"
//       controllers: [sofc, sfrbfnc] # controllers of the base case to run for this reading
//       candidates:
//         - name: per_second
//           chosen: true             # optional, default false
//           trace: true              # optional: write network_<id>_<name>.csv (u_R, mu, widths per sample)
//           verdict: "text..."       # steps 1-2 of the protocol, shown in the table
//           parameters: {flc: {error_change_per_second: true}}   # on top of the base case's controller
// Output: <out>/readings.csv (one row per reading x candidate x controller), <out>/readings.md (the
//         same as a table with each row's network verdict), the trace CSVs; the directory is
//         replaced only when everything succeeded. Deterministic: same files, same bytes.
//         ReadingsOptions::overrides (--set, overrides.hpp) edit the base case before any candidate
//         is read: a candidate's parameters still come on top; readings.md names them.
// Errors: ConfigError naming file, line, field and value (unknown keys, unknown controllers, bad
//         parameters) before anything runs.
#include <filesystem>

#include "experiment/overrides.hpp"

namespace armbench::experiment {

struct ReadingsOptions {
  std::filesystem::path file;  ///< the readings YAML
  std::filesystem::path out;
  Overrides
      overrides;  ///< --set: edits of the base case (and its actuator file) under every candidate; named in readings.md
  int jobs = 2;
  bool quiet = false;
  bool force = false;  ///< replace a previous readings output in `out` (output_policy.hpp)
};

/// Runs every candidate and writes the outputs; returns the number of rows.
std::size_t run_readings(const ReadingsOptions& options);

}  // namespace armbench::experiment
