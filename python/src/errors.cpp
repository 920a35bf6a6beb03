// Python exceptions for armbench's C++ errors, with the messages the CLI prints after
// "armbench: error: " (src/app/main.cpp): the same what() text, so a user sees the same file,
// line, field, value and bound.
//   ConfigError (ValueError)      a bad input file or value      (CLI exit 2)
//   ParameterError (ValueError)   a parameter key, value or bound (CLI exit 2)
//   UsageError (ValueError)       a malformed argument            (CLI exit 1)
//   OutputRefused (OSError)       --out refused by the output policy (CLI exit 2)
//   Unreachable (ValueError)      an IK target out of reach       (CLI ik: exit 1)
// Anything else derived from std::exception arrives as RuntimeError (pybind11's default).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "common/config_error.hpp"
#include "common/parameter_spec.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/output_policy.hpp"
#include "kinematics/unreachable_error.hpp"

namespace py = pybind11;

namespace armbench::python {

void bind_errors(py::module_& m) {
  // Order matters: pybind11 tries the most recently registered translator first, and
  // ParameterError derives from std::invalid_argument, ConfigError from std::runtime_error.
  py::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError).doc() =
      "A bad input file or value: the message names the file, line, field, value and bound (CLI exit 2).";
  py::register_exception<params::ParameterError>(m, "ParameterError", PyExc_ValueError).doc() =
      "An unknown parameter key, a value of the wrong type or outside its bounds (CLI exit 2).";
  py::register_exception<experiment::UsageError>(m, "UsageError", PyExc_ValueError).doc() =
      "A malformed argument, e.g. an empty controller name (CLI exit 1).";
  py::register_exception<experiment::OutputRefused>(m, "OutputRefused", PyExc_OSError).doc() =
      "The output directory is refused by armbench's --out policy (it is not a previous armbench output, or "
      "force was not given); nothing was written (CLI exit 2).";
  py::register_exception<kinematics::UnreachableError>(m, "Unreachable", PyExc_ValueError).doc() =
      "An inverse-kinematics target outside the workspace or the joint limits.";
}

}  // namespace armbench::python
