// Builds the btMultiBody of a RobotModel (see multibody_world.hpp for the conventions).
#include "plant/multibody_world.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace armbench::plant {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion bt_rot(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform bt(const Eigen::Isometry3d& t) { return btTransform(bt_rot(t.linear()), bt(t.translation())); }

// Mass properties of one Bullet body: its own link plus every link merged into it.
struct BodyMass {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  // (link-frame-of-body COM frame, mass, inertia about that COM) of each member
  std::vector<std::tuple<Eigen::Isometry3d, double, Eigen::Matrix3d>> parts;
};

constexpr int kArmGroup = 1 << 6;

}  // namespace

struct MultibodyWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  Impl() { world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &config); }
  ~Impl() {
    for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (body) world->removeMultiBody(body.get());
  }
};

MultibodyWorld::~MultibodyWorld() = default;

MultibodyWorld::MultibodyWorld(const model::RobotModel& model, const MultibodyOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  const std::size_t n_links = model.links.size();
  // Which joints stay moving joints in Bullet, and the actuated index of each model joint.
  std::vector<int> actuated_of_joint(model.joints.size(), -1);
  for (std::size_t i = 0; i < kNumJoints; ++i) actuated_of_joint[model.actuated[i]] = static_cast<int>(i);
  auto moving = [&](int ji) {
    const int a = actuated_of_joint[ji];
    return !model.joints[ji].fixed && !(a >= 0 && options_.locked[a]);
  };
  auto joint_value = [&](int ji) {
    const int a = actuated_of_joint[ji];
    return a >= 0 && options_.locked[a] ? options_.lock_position[a] : 0.0;
  };

  // 1. Bodies: the root and every link entered through a moving joint; others merge into the parent body.
  placement_.assign(n_links, {});
  std::vector<int> body_of_link(n_links, 0);
  std::vector<int> body_root_link{0};
  for (std::size_t li = 1; li < n_links; ++li) {
    const int ji = model.links[li].parent_joint;
    const auto& j = model.joints[ji];
    if (moving(ji)) {
      body_of_link[li] = static_cast<int>(body_root_link.size());
      body_root_link.push_back(static_cast<int>(li));
      placement_[li].body_to_link = Eigen::Isometry3d::Identity();
    } else {
      body_of_link[li] = body_of_link[j.parent_link_index];
      placement_[li].body_to_link =
          placement_[j.parent_link_index].body_to_link * j.origin * model::joint_motion(j, joint_value(ji));
    }
    placement_[li].bullet_link = body_of_link[li] - 1;
  }
  placement_[0].bullet_link = -1;
  const std::size_t n_bodies = body_root_link.size();

  // 2. Combined mass properties and principal (inertial) frame of each body.
  std::vector<BodyMass> masses(n_bodies);
  for (std::size_t li = 0; li < n_links; ++li) {
    const auto& l = model.links[li];
    if (l.mass <= 0.0) continue;
    auto& b = masses[body_of_link[li]];
    const Eigen::Isometry3d com = placement_[li].body_to_link * l.inertial_origin;
    b.mass += l.mass;
    b.first_moment += l.mass * com.translation();
    b.parts.emplace_back(com, l.mass, l.inertia);
  }
  inertial_.assign(n_bodies, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> principal(n_bodies, Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < n_bodies; ++b) {
    const auto& bm = masses[b];
    if (bm.mass <= 0.0) {
      if (b == 0) continue;  // a massless fixed base is fine
      throw std::invalid_argument("body of link '" + model.links[body_root_link[b]].name + "' has no mass");
    }
    const Eigen::Vector3d c = bm.first_moment / bm.mass;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const auto& [frame, m, I] : bm.parts) {
      const Eigen::Vector3d d = frame.translation() - c;
      const Eigen::Matrix3d R = frame.linear();
      // Rotate into the body axes, then the parallel-axis theorem.
      inertia += R * I * R.transpose() + m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // right-handed principal frame
    principal[b] = eig.eigenvalues();
    if (b == 0) continue;  // base frame = base_link frame (fixed base: its inertia is never used)
    inertial_[b].linear() = axes;
    inertial_[b].translation() = c;
  }

  // 3. The multibody, link by link, with Bullet's importer offsets.
  const int n_bt = static_cast<int>(n_bodies) - 1;
  impl_->body = std::make_unique<btMultiBody>(n_bt, masses[0].mass, bt(principal[0]), true, false);
  body_ = impl_->body.get();
  world_ = impl_->world.get();
  body_->setBaseWorldTransform(btTransform::getIdentity());
  joint_link_.fill(-1);
  for (std::size_t b = 1; b < n_bodies; ++b) {
    const int li = body_root_link[b];
    const int ji = model.links[li].parent_joint;
    const auto& j = model.joints[ji];
    const int parent_body = body_of_link[j.parent_link_index];
    const Eigen::Isometry3d parent_to_joint = placement_[j.parent_link_index].body_to_link * j.origin;
    const Eigen::Isometry3d offset_a = inertial_[parent_body].inverse() * parent_to_joint;
    const Eigen::Isometry3d offset_b = inertial_[b].inverse();
    const btQuaternion rot_parent_to_this = bt_rot(offset_b.linear()) * bt_rot(offset_a.linear()).inverse();
    const btVector3 axis = bt(offset_b.linear() * j.axis);
    const int link = static_cast<int>(b) - 1;
    if (j.kind == JointKind::Prismatic)
      body_->setupPrismatic(link, masses[b].mass, bt(principal[b]), parent_body - 1, rot_parent_to_this, axis,
                            bt(offset_a.translation()), bt(-offset_b.translation()), true);
    else
      body_->setupRevolute(link, masses[b].mass, bt(principal[b]), parent_body - 1, rot_parent_to_this, axis,
                           bt(offset_a.translation()), bt(-offset_b.translation()), true);
    const int a = actuated_of_joint[ji];
    if (a < 0) throw std::invalid_argument("moving joint '" + j.name + "' is not one of J1..J6");
    joint_link_[a] = link;
  }
  body_->finalizeMultiDof();
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setCanSleep(false);
  body_->setMaxCoordinateVelocity(1e4);  // default 100 rad/s would clamp the motor-side speeds
  body_->setHasSelfCollision(options_.self_collision);
  world_->addMultiBody(body_);
  world_->getSolverInfo().m_numIterations = options_.solver_iterations;
  world_->getSolverInfo().m_leastSquaresResidualThreshold = options_.solver_residual;
  if (options_.warm_start_articulated) world_->getSolverInfo().m_solverMode |= SOLVER_USE_ARTICULATED_WARMSTARTING;
  world_->setGravity(btVector3(0, 0, options_.gravity ? -9.81 : 0.0));

  for (std::size_t a = 0; a < kNumJoints; ++a) {
    const int link = joint_link_[a];
    if (link < 0) continue;
    const auto& j = model.actuated_joint(a);
    if (options_.joint_limits) {
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(body_, link, j.lower, j.upper);
      c->setMaxAppliedImpulse(1e6);
      world_->addMultiBodyConstraint(c.get());
      impl_->constraints.push_back(std::move(c));
    }
    if (options_.joint_friction) {
      auto m = std::make_unique<btMultiBodyJointMotor>(body_, link, 0.0, 0.0);
      friction_[a] = m.get();
      world_->addMultiBodyConstraint(m.get());
      impl_->constraints.push_back(std::move(m));
    }
  }

  // 4. Colliders. Always built: Bullet solves a multibody constraint (joint limits, friction
  // motors) only inside the simulation island of the link's collider, and a link without a
  // collider has island -1, so its constraints would be silently skipped. Without self-collision
  // the colliders collide with nothing (mask 0): there is nothing else in the world.
  if (options_.colliders) {
    for (std::size_t b = 0; b < n_bodies; ++b) {
      auto compound = std::make_unique<btCompoundShape>();
      for (std::size_t li = 0; li < n_links; ++li) {
        if (body_of_link[li] != static_cast<int>(b)) continue;
        for (const auto& p : model.links[li].collisions) {
          std::unique_ptr<btCollisionShape> s;
          if (p.shape == model::Primitive::Shape::Box)
            s = std::make_unique<btBoxShape>(bt(p.size * 0.5));
          else if (p.shape == model::Primitive::Shape::Cylinder)
            s = std::make_unique<btCylinderShapeZ>(btVector3(p.size[0], p.size[0], p.size[1] * 0.5));
          else
            s = std::make_unique<btSphereShape>(p.size[0]);
          compound->addChildShape(bt(inertial_[b].inverse() * placement_[li].body_to_link * p.origin), s.get());
          impl_->shapes.push_back(std::move(s));
        }
      }
      auto col = std::make_unique<btMultiBodyLinkCollider>(body_, static_cast<int>(b) - 1);
      col->setCollisionShape(compound.get());
      impl_->shapes.push_back(std::move(compound));
      col->setWorldTransform(btTransform::getIdentity());
      if (b == 0) col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world_->addCollisionObject(col.get(), kArmGroup, options_.self_collision ? kArmGroup : 0);
      if (b == 0)
        body_->setBaseCollider(col.get());
      else
        body_->getLink(static_cast<int>(b) - 1).m_collider = col.get();
      impl_->colliders.push_back(std::move(col));
    }
  }
  std::array<double, kNumJoints> zero{};
  set_state(zero, zero);
}

void MultibodyWorld::set_state(const std::array<double, kNumJoints>& q, const std::array<double, kNumJoints>& qd) {
  for (std::size_t a = 0; a < kNumJoints; ++a) {
    if (joint_link_[a] < 0) continue;
    body_->setJointPos(joint_link_[a], q[a]);
    body_->setJointVel(joint_link_[a], qd[a]);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body_->forwardKinematics(scratch_q, scratch_m);
  body_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}

double MultibodyWorld::q(std::size_t joint) const {
  return joint_link_[joint] < 0 ? options_.lock_position[joint] : body_->getJointPos(joint_link_[joint]);
}

double MultibodyWorld::qd(std::size_t joint) const {
  return joint_link_[joint] < 0 ? 0.0 : body_->getJointVel(joint_link_[joint]);
}

void MultibodyWorld::add_joint_torque(std::size_t joint, double tau) {
  if (joint_link_[joint] >= 0) body_->addJointTorque(joint_link_[joint], tau);
}

void MultibodyWorld::set_friction_limit(std::size_t joint, double force, double dt) {
  if (friction_[joint]) friction_[joint]->setMaxAppliedImpulse(force * dt);
}

void MultibodyWorld::step(double dt) { world_->stepSimulation(dt, 0); }

int MultibodyWorld::contact_count() const {
  int n = 0;
  btDispatcher* d = world_->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) n += d->getManifoldByIndexInternal(i)->getNumContacts();
  return n;
}

Eigen::Isometry3d MultibodyWorld::link_frame(std::size_t link_index) const {
  const auto& p = placement_[link_index];
  Eigen::Isometry3d com = Eigen::Isometry3d::Identity();  // the base: at the world origin
  if (p.bullet_link >= 0) {
    const btVector3 o = body_->localPosToWorld(p.bullet_link, btVector3(0, 0, 0));
    const btMatrix3x3 r = body_->localFrameToWorld(p.bullet_link, btMatrix3x3::getIdentity());
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) com.linear()(i, k) = r[i][k];
    com.translation() = Eigen::Vector3d(o.x(), o.y(), o.z());
  }
  return com * inertial_[p.bullet_link + 1].inverse() * p.body_to_link;
}

}  // namespace armbench::plant
