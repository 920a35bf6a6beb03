// armbench.export(): `armbench export` from Python (src/export/run_export.hpp): a run directory as
// results.mat and its fuzzy laws as .fis / .fll files, under the same --out policy.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "export/run_export.hpp"

namespace py = pybind11;

namespace armbench::python {

void bind_export(py::module_& m) {
  m.def(
      "export",
      [](const std::filesystem::path& run_dir, const std::filesystem::path& case_yaml, const std::filesystem::path& out,
         bool force, const std::vector<std::string>& overrides) {
        const exporting::ExportOptions o{run_dir, case_yaml, out, experiment::parse_overrides(overrides), force};
        exporting::ExportResult r;
        {
          py::gil_scoped_release release;
          r = exporting::export_run(o);
        }
        std::vector<std::filesystem::path> files;
        for (const std::string& f : r.files) files.push_back(r.dir / f);
        return files;
      },
      py::arg("run_dir"), py::arg("case_yaml"), py::arg("out"), py::arg("force") = false,
      py::arg("overrides") = std::vector<std::string>{},
      R"doc(Exports a run directory for MATLAB and fuzzylite users, as `armbench export` does.

Writes out/results.mat (struct metrics, timeseries.<controller>_c<cycle>, learned.<controller>,
rule_tables.<controller>: 7 x 7 x P) and one <controller>_J<i>.fis / .fll per fuzzy joint of each
controller with a fuzzy law (a zero-order Sugeno system on the scaled inputs E = beta1 e,
EC = beta2 ec; du = beta3 dU). case_yaml is the case file the run was made from, overrides the
"KEY=VALUE" list it was made with (its manifest's "overrides"; another list is a ConfigError). The
--out policy applies (OutputRefused). Returns the paths written.)doc");
}

}  // namespace armbench::python
