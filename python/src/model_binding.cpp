// armbench.Model: the immutable robot (URDF + actuator YAML, src/model) with the D-H forward and
// inverse kinematics of src/kinematics, in controller units (mm, deg) like `armbench fk` / `ik`.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <array>

#include "bindings.hpp"
#include "common/units.hpp"
#include "experiment/reference.hpp"
#include "kinematics/dh_kinematics.hpp"
#include "kinematics/inverse_kinematics.hpp"

namespace py = pybind11;

namespace armbench::python {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

kinematics::JointVector to_si(const Vector6& q_controller) {
  kinematics::JointVector q;
  units::joints_to_si(std::span<const double>(q_controller.data(), 6), std::span<double>(q.data(), 6));
  return q;
}

Eigen::Vector3d fk(const ModelData&, const Vector6& q) {
  const Eigen::Vector3d p = kinematics::DhKinematics::rvm1_slide().tool_position(to_si(q));
  return p * units::kMmPerM;
}

Eigen::Matrix4d tool_pose(const ModelData&, const Vector6& q) {
  Eigen::Matrix4d t = kinematics::DhKinematics::rvm1_slide().tool_pose(to_si(q)).matrix();
  t.block<3, 1>(0, 3) *= units::kMmPerM;
  return t;
}

Vector6 ik(const ModelData& m, const Eigen::Vector3d& xyz_mm, double q6_deg) {
  const kinematics::JointVector q = kinematics::solve_ik(
      xyz_mm / units::kMmPerM, experiment::joint_limits_from_model(m.robot), units::rad_from_deg(q6_deg));
  Vector6 out;
  units::joints_to_controller(std::span<const double>(q.data(), 6), std::span<double>(out.data(), 6));
  return out;
}

Vector6 limits(const ModelData& m, bool upper) {
  const kinematics::JointLimits l = experiment::joint_limits_from_model(m.robot);
  Vector6 out;
  units::joints_to_controller(std::span<const double>((upper ? l.upper : l.lower).data(), 6),
                              std::span<double>(out.data(), 6));
  return out;
}

SharedModel load(const std::string& urdf, const std::string& actuators) {
  auto data = std::make_shared<ModelData>();
  data->robot = model::load_urdf(urdf);
  data->actuators = model::load_actuators(actuators);
  data->actuators_file = actuators;
  return data;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<ModelData, std::shared_ptr<ModelData>>(m, "Model", R"doc(
The robot: a URDF and its drive-train data (actuator YAML), read and validated once.

Model(urdf=None, actuators=None) raises ConfigError naming the file, line, field and value of a bad
file; a file left out is the committed RV-M1 model's (armbench.default_model_files()).
Joint values are in controller units: J1 (slide) in mm, J2..J6 in degrees.)doc")
      .def(py::init([](std::optional<std::filesystem::path> urdf, std::optional<std::filesystem::path> actuators) {
             if (!urdf || !actuators) {  // the committed model, found as armbench._paths finds it
               const auto files = py::module_::import("armbench._paths")
                                      .attr("default_model_files")()
                                      .cast<std::pair<std::filesystem::path, std::filesystem::path>>();
               if (!urdf) urdf = files.first;
               if (!actuators) actuators = files.second;
             }
             return std::const_pointer_cast<ModelData>(load(urdf->string(), actuators->string()));
           }),
           py::arg("urdf") = py::none(), py::arg("actuators") = py::none())
      .def_property_readonly(
          "name", [](const ModelData& d) { return d.robot.name; }, "The URDF robot name.")
      .def_property_readonly(
          "urdf", [](const ModelData& d) { return d.robot.source_file; }, "The URDF file read.")
      .def_property_readonly(
          "actuators_file", [](const ModelData& d) { return d.actuators_file; }, "The actuator YAML read.")
      .def_property_readonly(
          "joint_names",
          [](const ModelData&) {
            std::vector<std::string> names(model::kActuatedJointNames.begin(), model::kActuatedJointNames.end());
            return names;
          },
          "URDF names of J1..J6.")
      .def_property_readonly(
          "lower", [](const ModelData& d) { return limits(d, false); }, "Lower joint limits of the URDF, mm / deg.")
      .def_property_readonly(
          "upper", [](const ModelData& d) { return limits(d, true); }, "Upper joint limits of the URDF, mm / deg.")
      .def_property_readonly(
          "total_mass", [](const ModelData& d) { return d.robot.total_mass(); },
          "Mass of every link with an <inertial>, kg.")
      .def("fk", &fk, py::arg("q"),
           "Tool-point position (x, y, z) in mm of the D-H model at joints q (6 values, mm / deg), as "
           "`armbench fk`.")
      .def("tool_pose", &tool_pose, py::arg("q"),
           "4x4 homogeneous transform of the tool point in the world (translation in mm).")
      .def("ik", &ik, py::arg("xyz"), py::arg("q6") = 0.0,
           "Joints (6 values, mm / deg) that put the tool point at xyz (mm) with the tool horizontal, "
           "elbow up, within the URDF's joint limits (q6: wrist roll, deg), as `armbench ik`. Raises "
           "Unreachable with the condition that fails.");
}

}  // namespace armbench::python
