// Reads the URDF through urdfdom into the immutable RobotModel and validates it (see
// robot_model.hpp): parse (urdfdom's complaints captured), links and joints breadth-first from the
// root, then the checks that need the whole tree (J1..J6 present and of the right kind, every
// moving link with mass).
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "common/config_error.hpp"
#include "common/input_file.hpp"
#include "model/robot_model.hpp"
#include "model/urdf_text_checks.hpp"

namespace armbench::model {
namespace {

// urdfdom reports parse problems through console_bridge; capture them so the ConfigError can
// quote urdfdom's own reason instead of printing it to stderr.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

// A bound, not a reading: the RV-M1 arm weighs 19 kg (models/README.md), its slide carriage a few
// kg; 1000 kg per link is far beyond anything on this robot, and 1e300 makes the physics diverge.
constexpr double kMaxLinkMassKg = 1000.0;

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  double qx, qy, qz, qw;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

Primitive to_primitive(const std::string& file, const std::string& field, const urdf::GeometrySharedPtr& g,
                       const urdf::Pose& origin) {
  if (!g) throw ConfigError(file, 0, field + "/geometry", "", "missing geometry");
  Primitive p;
  p.origin = to_isometry(origin);
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      p.shape = Primitive::Shape::Box;
      p.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      p.shape = Primitive::Shape::Cylinder;
      p.size = Eigen::Vector3d(c.radius, c.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*g);
      p.shape = Primitive::Shape::Sphere;
      p.size = Eigen::Vector3d(s.radius, 0.0, 0.0);
      break;
    }
    default:
      throw ConfigError(file, 0, field + "/geometry", "mesh", "only box, cylinder and sphere primitives are supported");
  }
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(p.size[k]) || p.size[k] < 0.0)
      throw ConfigError(file, 0, field + "/geometry", num(p.size[k]), "primitive dimensions must be finite and >= 0");
  }
  return p;
}

void validate_inertia(const std::string& file, const LinkSpec& link) {
  const std::string field = "link[" + link.name + "]/inertial";
  if (!std::isfinite(link.mass)) throw ConfigError(file, 0, field + "/mass", num(link.mass), "mass must be finite");
  if (link.mass < 0.0) throw ConfigError(file, 0, field + "/mass", num(link.mass), "mass must be >= 0");
  if (link.mass > kMaxLinkMassKg)
    throw ConfigError(file, 0, field + "/mass", num(link.mass), "mass must be <= 1000 kg (the whole RV-M1 is 19 kg)");
  const Eigen::Matrix3d& I = link.inertia;
  if (!I.allFinite()) throw ConfigError(file, 0, field + "/inertia", "", "inertia entries must be finite");
  if (link.mass == 0.0) {
    if (I.norm() != 0.0)
      throw ConfigError(file, 0, field + "/inertia", num(I.norm()), "a massless link must have zero inertia");
    return;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  const Eigen::Vector3d& p = eig.eigenvalues();  // ascending
  const std::string values = num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " (principal " + num(p[0]) + " " +
                             num(p[1]) + " " + num(p[2]) + ")";
  if (p[0] <= 0.0) throw ConfigError(file, 0, field + "/inertia", values, "inertia must be positive definite");
  // A rigid body's principal moments obey I_a + I_b >= I_c (equality for a lamina).
  const double tol = 1e-9 * p[2];
  if (p[0] + p[1] < p[2] - tol)
    throw ConfigError(file, 0, field + "/inertia", values,
                      "principal moments break the triangle inequality (I1 + I2 >= I3): not a rigid body");
}

// The file's text parsed by urdfdom; a malformed file is a ConfigError quoting urdfdom's reason.
constexpr std::uintmax_t kMaxUrdfBytes = 16u << 20;  // models/rvm1_slide.urdf is about 10 kB
constexpr int kMaxUrdfDepth = 64;

urdf::ModelInterfaceSharedPtr parse_urdf_file(const std::string& path) {
  std::istringstream buffer(read_input_file(path, kMaxUrdfBytes));  // regular files only, size-capped
  check_xml_depth(buffer.str(), path, kMaxUrdfDepth);
  check_mass_values(buffer.str(), path);
  check_joint_graph(buffer.str(), path);

  // console_bridge's handler is process-global: serialise concurrent loads.
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  CapturingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(buffer.str());
  } catch (const std::exception& e) {
    handler.messages += e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!urdf || !urdf->getRoot())
    throw ConfigError(path, 0, "robot", "",
                      "malformed URDF" + (handler.messages.empty() ? std::string() : ": " + handler.messages));
  return urdf;
}

// A link's inertia (validated) and its visual and collision primitives.
LinkSpec read_link(const std::string& path, const urdf::Link& ul) {
  LinkSpec link;
  link.name = ul.name;
  const std::string field = "link[" + link.name + "]";
  if (ul.inertial) {
    link.mass = ul.inertial->mass;
    link.inertial_origin = to_isometry(ul.inertial->origin);
    const auto& in_ = *ul.inertial;
    link.inertia << in_.ixx, in_.ixy, in_.ixz, in_.ixy, in_.iyy, in_.iyz, in_.ixz, in_.iyz, in_.izz;
  }
  validate_inertia(path, link);
  for (const auto& v : ul.visual_array) {
    Primitive p = to_primitive(path, field + "/visual", v->geometry, v->origin);
    if (v->material) {
      const auto& c = v->material->color;
      p.rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
    }
    link.visuals.push_back(p);
  }
  for (const auto& c : ul.collision_array)
    link.collisions.push_back(to_primitive(path, field + "/collision", c->geometry, c->origin));
  return link;
}

// fixed, prismatic or revolute; anything else is a ConfigError.
void read_joint_type(const std::string& path, const urdf::Joint& uj, JointSpec& j) {
  switch (uj.type) {
    case urdf::Joint::FIXED:
      j.fixed = true;
      break;
    case urdf::Joint::PRISMATIC:
      j.kind = JointKind::Prismatic;
      break;
    case urdf::Joint::REVOLUTE:
      j.kind = JointKind::Revolute;
      break;
    default:
      throw ConfigError(path, 0, "joint[" + j.name + "]/type", std::to_string(static_cast<int>(uj.type)),
                        "only fixed, prismatic and revolute joints are supported");
  }
}

// A moving joint's axis (non-zero, normalised) and <limit> (finite lower < upper, velocity > 0, effort >= 0).
void read_joint_motion(const std::string& path, const urdf::Joint& uj, JointSpec& j) {
  const std::string jfield = "joint[" + j.name + "]";
  Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-12)
    throw ConfigError(path, 0, jfield + "/axis", num(axis.norm()), "joint axis must be a non-zero vector");
  j.axis = axis.normalized();
  if (!uj.limits) throw ConfigError(path, 0, jfield + "/limit", "", "a moving joint needs a <limit>");
  j.lower = uj.limits->lower;
  j.upper = uj.limits->upper;
  j.velocity_limit = uj.limits->velocity;
  j.effort_limit = uj.limits->effort;
  if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || !(j.lower < j.upper))
    throw ConfigError(path, 0, jfield + "/limit", num(j.lower) + " " + num(j.upper), "needs finite lower < upper");
  if (!std::isfinite(j.velocity_limit) || j.velocity_limit <= 0.0)
    throw ConfigError(path, 0, jfield + "/limit/velocity", num(j.velocity_limit), "must be > 0");
  if (!std::isfinite(j.effort_limit) || j.effort_limit < 0.0)
    throw ConfigError(path, 0, jfield + "/limit/effort", num(j.effort_limit), "must be >= 0");
}

JointSpec read_joint(const std::string& path, const urdf::Joint& uj, const std::map<std::string, int>& link_ids,
                     int child_link_index) {
  JointSpec j;
  j.name = uj.name;
  j.parent_link = uj.parent_link_name;
  j.child_link = uj.child_link_name;
  j.parent_link_index = link_ids.at(j.parent_link);
  j.child_link_index = child_link_index;
  j.origin = to_isometry(uj.parent_to_joint_origin_transform);
  read_joint_type(path, uj, j);
  if (!j.fixed) read_joint_motion(path, uj, j);
  return j;
}

// Breadth-first from the root so that parents precede children in links and joints. A link reached
// twice (a joint closes a loop: urdfdom keeps the link's last parent and lists it as a child of
// both) or a link not reached at all (a loop or a tree apart from the root's) is a kinematic cycle
// or a second tree: a URDF is one tree.
void read_tree(const std::string& path, const urdf::ModelInterface& urdf, RobotModel& model) {
  std::vector<urdf::LinkConstSharedPtr> queue{urdf.getRoot()};
  std::set<std::string> queued{urdf.getRoot()->name};
  std::map<std::string, int> link_ids;
  for (std::size_t qi = 0; qi < queue.size(); ++qi) {
    const urdf::Link& ul = *queue[qi];
    for (const auto& child : ul.child_links)
      if (!queued.insert(child->name).second)
        throw ConfigError(path, 0, "link[" + child->name + "]", "",
                          "kinematic cycle: reached again as a child of link '" + ul.name +
                              "' (a URDF must be a tree: every link has one parent joint)");
    LinkSpec link = read_link(path, ul);
    if (const auto& uj = ul.parent_joint) {
      model.joints.push_back(read_joint(path, *uj, link_ids, static_cast<int>(model.links.size())));
      link.parent_joint = static_cast<int>(model.joints.size()) - 1;
    }
    link_ids[link.name] = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
    for (const auto& child : ul.child_links) queue.push_back(child);
  }
  std::vector<urdf::LinkSharedPtr> all;
  urdf.getLinks(all);
  for (const auto& l : all)
    if (!queued.count(l->name))
      throw ConfigError(path, 0, "link[" + l->name + "]", "",
                        "not connected to the root link '" + urdf.getRoot()->name +
                            "' (a kinematic cycle or a second tree; a URDF must be one tree)");
}

// J1..J6 by their URDF names (kActuatedJointNames), each of the kind the layout says.
void find_actuated_joints(const std::string& path, RobotModel& model) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const std::string name(kActuatedJointNames[i]);
    const int ji = model.joint_index(name);
    if (ji < 0)
      throw ConfigError(path, 0, "joint[" + name + "]", "",
                        std::string("missing joint ") + std::string(kJointLabels[i]) + " ('" + name + "')");
    const JointSpec& j = model.joints[ji];
    if (j.fixed || j.kind != kJointKinds[i])
      throw ConfigError(path, 0, "joint[" + name + "]/type", j.fixed ? "fixed" : "other",
                        std::string(kJointLabels[i]) + " must be " +
                            (kJointKinds[i] == JointKind::Prismatic ? "prismatic" : "revolute"));
    model.actuated[i] = ji;
  }
}

// Every link moved by a joint must carry mass itself or through fixed children (Bullet needs it);
// checked where the plant merges fixed links, here only the actuated children are checked.
void check_moving_masses(const std::string& path, const RobotModel& model) {
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointSpec& j = model.actuated_joint(i);
    double m = 0.0;
    // Sum the child link and every link hanging from it by fixed joints only.
    std::vector<int> stack{j.child_link_index};
    while (!stack.empty()) {
      const int li = stack.back();
      stack.pop_back();
      m += model.links[li].mass;
      for (const auto& jj : model.joints)
        if (jj.fixed && jj.parent_link_index == li) stack.push_back(jj.child_link_index);
    }
    if (!(m > 0.0))
      throw ConfigError(path, 0, "link[" + j.child_link + "]/inertial/mass", num(m),
                        "a link moved by a joint must have a positive mass");
  }
}

}  // namespace

RobotModel load_urdf(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr urdf = parse_urdf_file(path);
  // urdfdom's links own their children (shared_ptr): a kinematic cycle in the file is a reference
  // cycle that would leak. The model is copied out below; break every child list when done.
  struct BreakLinkCycles {
    urdf::ModelInterface& m;
    ~BreakLinkCycles() {
      for (auto& [name, link] : m.links_) link->child_links.clear();
    }
  } const break_cycles{*urdf};
  RobotModel model;
  model.source_file = path;
  model.name = urdf->getName();
  read_tree(path, *urdf, model);
  find_actuated_joints(path, model);
  check_moving_masses(path, model);
  return model;
}

}  // namespace armbench::model
