// armbench.Controller: the controller core of src/control (the same objects the simulator and
// armbench-rt run, so the same numbers bit for bit), built from a kind and a dict of parameters
// set through the controller schema (docs/parameters.md).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <array>
#include <sstream>

#include "bindings.hpp"
#include "control/controller_factory.hpp"
#include "control/controller_schema.hpp"
#include "parameter_dict.hpp"

namespace py = pybind11;

namespace armbench::python {
namespace {

using Vector = Eigen::VectorXd;

class PyController {
 public:
  PyController(const std::string& kind, const py::dict& parameters, double sample_period)
      : config_(configure(kind, parameters, sample_period)),
        controller_(control::make_controller(config_)),
        command_(controller_->num_joints()) {}

  Vector update(std::int64_t k, const Vector& reference, const Vector& measured) {
    check_size("reference", reference);
    check_size("measured", measured);
    controller_->update(k, std::span<const double>(reference.data(), n()),
                        std::span<const double>(measured.data(), n()), std::span<double>(command_.data(), n()));
    return command_;
  }

  std::pair<Vector, Vector> last_command_parts() const {
    Vector law(n()), compensator(n());
    controller_->last_command_parts(std::span<double>(law.data(), n()), std::span<double>(compensator.data(), n()));
    return {law, compensator};
  }

  std::string save_state() const {
    std::ostringstream out;
    controller_->save_learned_state(out);
    return out.str();
  }
  void load_state(const std::string& text) {
    std::istringstream in(text);
    controller_->load_learned_state(in);
  }
  py::dict fault() const {
    const control::Fault f = controller_->fault();
    py::dict d;
    d["code"] = std::string(control::to_string(f.code));
    d["sample"] = f.sample;
    d["joint"] = f.joint;
    return d;
  }
  std::string get(const std::string& key) const { return control::controller_schema().get_text(config_, key); }
  control::Controller& core() const { return *controller_; }
  const control::ControllerConfig& config() const { return config_; }
  std::size_t n() const { return controller_->num_joints(); }

 private:
  static control::ControllerConfig configure(const std::string& kind, const py::dict& parameters,
                                             double sample_period) {
    const auto k = control::parse_controller_kind(kind);
    if (!k)
      throw params::ParameterError("kind", kind, "unknown controller kind (one of: " + control::kind_names() + ")");
    control::ControllerConfig cfg;
    cfg.kind = *k;
    cfg.sample_period = sample_period;
    apply_parameter_dict(control::controller_schema(), cfg, parameters);
    control::validate(cfg);
    return cfg;
  }
  void check_size(const char* what, const Vector& v) const {
    if (static_cast<std::size_t>(v.size()) != n())
      throw py::value_error(std::string(what) + ": expected " + std::to_string(n()) + " values, got " +
                            std::to_string(v.size()));
  }

  control::ControllerConfig config_;
  std::unique_ptr<control::Controller> controller_;
  Vector command_;
};

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PyController>(m, "Controller", R"doc(
A controller of armbench's core: the same C++ objects the simulator and armbench-rt run.

Controller(kind, parameters={}, sample_period=0.005)
  kind        "flc", "sofc", "sfrbfnc", "pid", "hfnc" or "sofc_pid" (armbench.controller_kinds())
  parameters  {key: value} by the keys of docs/parameters.md / armbench.parameters("controller"),
              e.g. {"sofc.gamma": 0.5, "pid.kp": [2, 2, 2, 2, 2, 1], "safety.fault_action": "zero"}
  sample_period  s, the control period (a case file's 1 / control_rate_hz)
A bad kind, key or value raises ParameterError with the message a case file would give.

update(k, reference, measured) -> command: one sample (k = 0 after reset()), joint values in mm /
deg, command in volts. It never raises on bad numbers: a NaN input is a fault (fault()) and the
safety layer's action applies, as on the card.)doc")
      .def(py::init<const std::string&, const py::dict&, double>(), py::arg("kind"), py::arg("parameters") = py::dict(),
           py::arg("sample_period") = 0.005)
      .def("update", &PyController::update, py::arg("k"), py::arg("reference"), py::arg("measured"),
           "One control sample: the command u*(k) in volts (num_joints values).")
      .def(
          "reset", [](PyController& c) { c.core().reset(); },
          "Clears the dynamic state (previous error and command, fault), keeps what was learned: the "
          "start of a learning cycle.")
      .def("last_command_parts", &PyController::last_command_parts,
           "(law, compensator) of the last command: the fuzzy law or PID part and u_R of eq. 17.")
      .def("fault", &PyController::fault, "The last fault: {'code', 'sample', 'joint'} ('none' when clear).")
      .def(
          "clear_fault", [](PyController& c) { c.core().clear_fault(); }, "Clears the latched fault.")
      .def("save_state", &PyController::save_state,
           "The learned state (rule tables, network parameters, LM damping) as the text of a "
           "learned_<controller>.txt file.")
      .def("load_state", &PyController::load_state, py::arg("text"),
           "Loads what save_state() (or a learned_<controller>.txt) holds; the next outputs are then "
           "exactly those of the saved controller. Raises RuntimeError on malformed text.")
      .def("get", &PyController::get, py::arg("key"), "A parameter's value as text, e.g. get('sofc.gamma').")
      .def_property_readonly(
          "name", [](const PyController& c) { return std::string(c.core().name()); }, "The kind's name.")
      .def_property_readonly("num_joints", &PyController::n, "Joints controlled (6).")
      .def_property_readonly(
          "sample_period", [](const PyController& c) { return c.config().sample_period; }, "The control period, s.");
}

}  // namespace armbench::python
