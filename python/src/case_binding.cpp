// armbench.Case: a case file (experiments/caseN.yaml) read and checked as `armbench run` reads it,
// with its reference trajectory sampled at the control rate and the configuration of its plant and
// controllers as {key: text} dicts for armbench.Plant and armbench.Controller (the schema's text
// form reads back to the same values, so a controller made from the dict is the runner's).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "control/controller_schema.hpp"
#include "experiment/case_config.hpp"
#include "experiment/overrides.hpp"
#include "experiment/reference.hpp"
#include "plant/plant_options_schema.hpp"

namespace py = pybind11;

namespace armbench::python {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct CaseData {
  experiment::CaseConfig cfg;
  SharedModel model;
  experiment::ReferenceTable reference;
};

template <class Config>
py::dict as_text_dict(const params::Schema<Config>& schema, const Config& c) {
  py::dict d;
  for (const auto& p : schema.parameters()) {
    if (!p.spec.set_by.empty()) continue;  // set from elsewhere (control_rate_hz, seed)
    d[py::str(std::string(p.spec.key))] = schema.get_text(c, p.spec.key);
  }
  return d;
}

CaseData load(const std::filesystem::path& yaml, const std::optional<std::filesystem::path>& actuators,
              const std::vector<std::string>& overrides) {
  CaseData c;
  c.cfg = experiment::load_case(yaml, experiment::parse_overrides(overrides));
  if (actuators) c.cfg.actuators = *actuators;
  auto m = std::make_shared<ModelData>();
  m->robot = model::load_urdf(c.cfg.urdf.string());
  m->actuators = experiment::load_case_actuators(c.cfg);  // the actuator file with its overrides
  m->actuators_file = c.cfg.actuators.string();
  c.model = m;
  c.reference = experiment::make_reference(c.cfg, experiment::joint_limits_from_model(m->robot));
  return c;
}

const experiment::ControllerRun& find(const CaseData& c, const std::string& name) {
  const experiment::ControllerRun* r = c.cfg.find(name);
  if (r == nullptr) throw ConfigError(c.cfg.file.string(), 0, "controllers", name, "controller not in this case file");
  return *r;
}

Matrix joints(const CaseData& c) {
  Matrix m(static_cast<Eigen::Index>(c.reference.size()), 6);
  for (std::size_t k = 0; k < c.reference.size(); ++k)
    for (std::size_t j = 0; j < 6; ++j)
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = c.reference.joints[k][j];
  return m;
}

py::object tool(const CaseData& c) {
  if (!c.reference.cartesian) return py::none();
  Matrix m(static_cast<Eigen::Index>(c.reference.size()), 3);
  for (std::size_t k = 0; k < c.reference.size(); ++k)
    for (std::size_t j = 0; j < 3; ++j)
      m(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = c.reference.tool_mm[k][j];
  return py::cast(m);
}

py::dict plant_options(const CaseData& c) {
  plant::PlantOptions o = c.cfg.plant;
  o.noise_seed = c.cfg.seed;  // as the runner sets it (case_runner.cpp)
  py::dict d = as_text_dict(plant::plant_options_schema(), o);
  d["noise_seed"] = std::to_string(o.noise_seed);
  return d;
}

using CaseClass = py::class_<CaseData>;

/// The sampled reference and the plant the runner builds for it.
void def_reference(CaseClass& c) {
  c.def_property_readonly("control_rate_hz", [](const CaseData& d) { return d.cfg.control_rate_hz; })
      .def_property_readonly(
          "sample_period", [](const CaseData& d) { return d.cfg.sample_period(); }, "1 / control_rate_hz, s.")
      .def_property_readonly(
          "physics_steps_per_sample",
          [](const CaseData& d) { return std::llround(d.cfg.sample_period() / d.cfg.plant.physics_dt); },
          "Physics steps in one control sample (as the runner advances the plant).")
      .def_property_readonly("seed", [](const CaseData& d) { return d.cfg.seed; })
      .def_property_readonly(
          "t", [](const CaseData& d) { return d.reference.t; }, "Sample times, s.")
      .def_property_readonly("reference", &joints, "Joint references, one row per sample (K x 6, mm / deg).")
      .def_property_readonly("tool_reference", &tool,
                             "Planned tool-point path (K x 3, mm) of a workspace case, None for joint_sine.")
      .def_property_readonly("plant_options", &plant_options,
                             "The plant options the runner uses ({key: text}; Plant(case.model, "
                             "case.plant_options)).");
}

/// The case's controllers: names, kinds, parameters, cycles.
void def_controllers(CaseClass& c) {
  c.def_property_readonly(
       "controllers",
       [](const CaseData& d) {
         std::vector<std::string> names;
         for (const auto& r : d.cfg.controllers) names.push_back(r.name);
         return names;
       },
       "The case's controllers, in its order.")
      .def_property_readonly(
          "initial_state_from", [](const CaseData& d) { return d.cfg.initial_state_from; },
          "Run directory whose learned_<controller>.txt the case starts from ('' for none).")
      .def(
          "controller_kind",
          [](const CaseData& d, const std::string& name) {
            return std::string(control::to_string(find(d, name).config.kind));
          },
          py::arg("name"), "The kind of the named controller (its preset: flc, sofc, ...).")
      .def(
          "controller_parameters",
          [](const CaseData& d, const std::string& name) {
            return as_text_dict(control::controller_schema(), find(d, name).config);
          },
          py::arg("name"),
          "Every parameter of the named controller as the case sets it ({key: text}; "
          "Controller(kind, case.controller_parameters(name), case.sample_period)).")
      .def(
          "cycles", [](const CaseData& d, const std::string& name) { return find(d, name).cycles; }, py::arg("name"),
          "The reported cycle count of the named controller.");
}

}  // namespace

void bind_case(py::module_& m) {
  CaseClass c(m, "Case", R"doc(
A case file read and checked as `armbench run` reads it: Case(yaml, actuators=None, overrides=[]).

A bad file raises ConfigError naming the file, line, field and value; an unreachable or
out-of-limit reference raises ConfigError at the trajectory field. `actuators` replaces the case's
model.actuators (as `armbench run --actuators`); overrides are "KEY=VALUE" texts as `--set`
("controllers.sofc.gamma=0.5", "plant.actuators.J3.motor.kt=0.06"); armbench.Env takes a dict.)doc");
  c.def(py::init(&load), py::arg("yaml"), py::arg("actuators") = py::none(),
        py::arg("overrides") = std::vector<std::string>{})
      .def_property_readonly(
          "name", [](const CaseData& d) { return d.cfg.name; }, "The case name (metrics.csv).")
      .def_property_readonly("description", [](const CaseData& d) { return d.cfg.description; })
      .def_property_readonly(
          "file", [](const CaseData& d) { return d.cfg.file.string(); }, "The YAML read.")
      .def_property_readonly(
          "model", [](const CaseData& d) { return std::const_pointer_cast<ModelData>(d.model); },
          "The case's Model (URDF + actuators).");
  def_reference(c);
  def_controllers(c);
}

}  // namespace armbench::python
