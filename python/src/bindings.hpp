#pragma once
// The Python module armbench._core (pybind11): one bind_* function per part, called by module.cpp.
//
// Inputs : the module object. Outputs: the classes and functions each part adds.
// Units at this boundary are the controller's (mm for J1, deg for J2..J6, V, A), as the CLI's;
// NumPy arrays in and out (Eigen at the C++ side).
#include <pybind11/pybind11.h>

#include <memory>

#include "model/actuator_model.hpp"
#include "model/robot_model.hpp"

namespace armbench::python {

/// The immutable robot a Python Model holds: URDF, actuator data, and the URDF's joint limits.
struct ModelData {
  model::RobotModel robot;
  model::ActuatorSet actuators;
  std::string actuators_file;
};
using SharedModel = std::shared_ptr<const ModelData>;

void bind_errors(pybind11::module_& m);
void bind_model(pybind11::module_& m);
void bind_plant(pybind11::module_& m);
void bind_controller(pybind11::module_& m);
void bind_case(pybind11::module_& m);
void bind_run(pybind11::module_& m);
void bind_export(pybind11::module_& m);

}  // namespace armbench::python
