#pragma once
// A Python dict of parameters applied to a config through its parameter schema (the same keys,
// bounds and messages as a case file and `armbench params`): {"sofc.gamma": 0.5,
// "pid.kp": [2, 2, 2, 2, 2, 1], "safety.fault_action": "zero", "J3.motor.kt": 0.06}.
//
// Input : the schema, the config to change, the dict. A str value is parsed as the schema parses
//         text (choice names, true/false, numbers); a bool, a number or a sequence of numbers is set
//         as such. Output: the config, every value bounds-checked. Errors: ParameterError naming
//         the key, the value and the bound; TypeError for a value of another Python type.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "common/parameter_schema.hpp"

namespace armbench::python {

template <class Config>
void apply_parameter_dict(const params::Schema<Config>& schema, Config& cfg, const pybind11::dict& values) {
  namespace py = pybind11;
  for (const auto& [k, v] : values) {
    const std::string key = py::str(k);
    if (py::isinstance<py::str>(v)) {
      schema.set_text(cfg, key, v.template cast<std::string>());
    } else if (py::isinstance<py::bool_>(v)) {
      schema.set(cfg, key, v.template cast<bool>() ? 1.0 : 0.0);
    } else if (py::isinstance<py::sequence>(v) || py::hasattr(v, "__array__")) {
      const std::vector<double> list = v.template cast<std::vector<double>>();
      schema.set(cfg, key, std::span<const double>(list));
    } else {
      schema.set(cfg, key, v.template cast<double>());
    }
  }
}

}  // namespace armbench::python
