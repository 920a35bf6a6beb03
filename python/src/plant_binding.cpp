// armbench.Plant: the simulated robot (src/plant: Bullet multibody + DC servo drive trains +
// encoders) stepped from Python. step() holds the voltages for n physics steps, with the GIL
// released, and returns the state a controller and a researcher read (PlantState).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <array>

#include "bindings.hpp"
#include "common/units.hpp"
#include "parameter_dict.hpp"
#include "plant/plant_options_schema.hpp"
#include "plant/robot_plant.hpp"

namespace py = pybind11;

namespace armbench::python {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Counts6 = Eigen::Matrix<std::int64_t, 6, 1>;

/// What Plant.step returns; controller units at the boundary.
struct PlantState {
  double time = 0.0;  ///< s since reset
  Vector6 q;          ///< true joint positions, mm / deg (not quantized)
  Vector6 qd;         ///< joint velocities, mm/s / deg/s
  Vector6 current;    ///< motor currents, A
  Vector6 measured;   ///< encoder-quantized positions, mm / deg (what a controller may see)
  Counts6 counts;     ///< raw x4 encoder counts (what a PCI-8136 counter holds)
};

class Plant {
 public:
  Plant(SharedModel model, const py::dict& options) : model_(std::move(model)), plant_(make(*model_, options)) {}

  void reset(const Vector6& q0) { plant_.reset(std::span<const double>(q0.data(), 6)); }

  PlantState step(const Vector6& volts, long n) {
    if (n < 0) throw py::value_error("n_physics_steps must be >= 0, got " + std::to_string(n));
    {
      py::gil_scoped_release release;
      plant_.set_voltage(std::span<const double>(volts.data(), 6));
      for (long i = 0; i < n; ++i) plant_.step();
    }
    return state();
  }

  PlantState state() const {
    PlantState s;
    s.time = plant_.time();
    plant_.measured_positions(std::span<double>(s.measured.data(), 6));
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      const JointKind kind = model_->robot.actuated_joint(j).kind;
      const plant::JointState js = plant_.joint_state(j);
      const auto i = static_cast<Eigen::Index>(j);
      s.q[i] = units::to_controller(kind, js.q);
      s.qd[i] = units::to_controller(kind, js.qd);
      s.current[i] = plant_.motor_state(j).current;
      s.counts[i] = plant_.encoder_count(j);
    }
    return s;
  }

  void set_external_torque(const Vector6& t) { plant_.set_external_torque(std::span<const double>(t.data(), 6)); }
  double physics_dt() const { return plant_.options().physics_dt; }
  Vector6 counts_per_unit() const {
    Vector6 c;
    for (std::size_t j = 0; j < kNumJoints; ++j) c[static_cast<Eigen::Index>(j)] = plant_.counts_per_unit(j);
    return c;
  }
  const SharedModel& model() const { return model_; }

 private:
  static plant::RobotPlant make(const ModelData& m, const py::dict& options) {
    plant::PlantOptions o;
    apply_parameter_dict(plant::plant_options_schema(), o, options);
    plant::plant_options_schema().check(o);
    return plant::RobotPlant(m.robot, m.actuators, o);
  }

  SharedModel model_;
  plant::RobotPlant plant_;
};

}  // namespace

void bind_plant(py::module_& m) {
  py::class_<PlantState>(m, "PlantState", "The plant's state after a step; controller units (mm, deg).")
      .def_readonly("time", &PlantState::time, "Simulated time since reset, s.")
      .def_readonly("q", &PlantState::q, "True joint positions, mm / deg (not quantized).")
      .def_readonly("qd", &PlantState::qd, "Joint velocities, mm/s / deg/s.")
      .def_readonly("current", &PlantState::current, "Motor currents, A.")
      .def_readonly("measured", &PlantState::measured,
                    "Encoder-quantized joint positions, mm / deg: what a controller may see.")
      .def_readonly("counts", &PlantState::counts, "Raw quadrature (x4) encoder counts, int64.")
      .def("__repr__", [](const PlantState& s) { return "<PlantState t=" + std::to_string(s.time) + " s>"; });

  py::class_<Plant>(m, "Plant", R"doc(
The simulated robot: a Bullet multibody of the model driven by six DC servo drive trains
(saturation, amplifier, motor, current limit, backlash, friction) and observed by encoders.

Plant(model, options={}) takes the plant options of a case file's `plant:` block by key
(armbench.parameters("plant"): physics_dt, friction, gravity, actuators, self_collision,
encoder_noise_counts, noise_seed, exact_joint_stiction); a bad key or value raises ParameterError.
After construction the plant is at rest at q = 0; reset(q0) puts it at rest at q0.)doc")
      .def(py::init<SharedModel, const py::dict&>(), py::arg("model"), py::arg("options") = py::dict())
      .def("reset", &Plant::reset, py::arg("q0"),
           "At rest at q0 (6 values, mm / deg), currents zero, time zero. Raises ValueError outside the "
           "joint limits.")
      .def("step", &Plant::step, py::arg("voltages"), py::arg("n_physics_steps") = 1,
           "Holds the six command voltages (V, clamped to each drive's +-command_limit) for n physics "
           "steps of physics_dt (the GIL is released meanwhile) and returns the PlantState.")
      .def("state", &Plant::state, "The PlantState now, without stepping.")
      .def("set_external_torque", &Plant::set_external_torque, py::arg("torques"),
           "Six joint forces/torques (N, N m) added at the joints every step until changed (disturbances).")
      .def_property_readonly("physics_dt", &Plant::physics_dt, "The physics step, s.")
      .def_property_readonly("counts_per_unit", &Plant::counts_per_unit,
                             "Encoder counts per mm (J1) or per degree (J2..J6).")
      .def_property_readonly("model", &Plant::model, "The Model the plant was built from.");
}

}  // namespace armbench::python
