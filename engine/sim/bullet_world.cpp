#include "sim/bullet_world.h"

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

#include "common/errors.h"
#include "sim/joint_damping_constraint.h"

namespace blaberus::sim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

btVector3 bt(const Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt_rotation(const Matrix3d& m) {
  const Eigen::Quaterniond q(m);
  return {q.x(), q.y(), q.z(), q.w()};
}
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt_rotation(t.linear()), bt(Vector3d(t.translation())));
}

// Collision groups: robot parts meet the ground, never each other (the seed's model had no
// self-collision either, and it keeps the broadphase cheap).
constexpr int kGroundGroup = 1, kRobotGroup = 2;

// Joint damping: how often each joint's effective inertia I is looked at again, and above which
// c dt / I its damping is solved inside the step. Added explicitly, the damping multiplies the
// joint's own rate by (1 - c dt / I) per step: it decays without changing sign below 1, rings
// between 1 and 2 and diverges past 2 (a 2 ms step diverged at 0.31 s, LF.ft at 64 rad/s). Each
// solved joint is a constraint row; the four front and middle FT joints solved at 1 ms (from 0.3)
// cost 10 % of the walking run's rate and moved no walking metric beyond its ensemble noise
// (README, convergence study). At 1 ms every joint is below 1 (the front FT joints 0.8-0.9), so
// none is solved; at 2 ms the front and middle FT joints are.
constexpr int kDampingReviewSteps = 50;
constexpr double kImplicitDampingAbove = 1.0;
// A joint far below the threshold is looked at only every kFarReviews-th review: its inertia would
// have to fall 4 times to need the row and 8 times to ring out of control, which a leg's pose does
// not do in 200 ms. (At 1 ms most joints sit below 0.1; the review of all 24 cost 1 % of a run.)
constexpr int kFarReviews = 4;
constexpr double kFarBelow = kImplicitDampingAbove / kFarReviews;

}  // namespace

struct BulletWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btMultiBody* body = nullptr;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btCollisionObject>> ground;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;  // joint limits and joint damping
  std::unique_ptr<btMultiBody> owned_body;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_dv;
  std::vector<JointDampingConstraint*> damping;  // per joint, owned by `limits`; in the world while
                                                 // active (it visits every constraint it holds, every step)
  std::vector<double> unit_torque, response;      // review_joint_damping's scratch
  int steps_since_review = kDampingReviewSteps - 1;
  int reviews = 0;                    // since set_state()
  std::vector<double> damping_ratio;  // per joint, c dt / I at its last review
  std::vector<Vector3d> foot_local;  // per leg, in its tibia link's frame
  std::vector<int> collider_link;    // per collider: link index (-1 body)

  ~Impl() {
    for (auto& l : limits) world.removeMultiBodyConstraint(l.get());  // one not in the world is skipped
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& g : ground) world.removeCollisionObject(g.get());
    if (body) world.removeMultiBody(body);
  }
};

BulletWorld::BulletWorld(const RobotDynamics& rd, const BulletWorldOptions& options, const std::vector<GroundPiece>& ground)
    : rd_(rd), o_(options), impl_(std::make_unique<Impl>()) {
  auto& w = impl_->world;
  w.setGravity(btVector3(0, 0, -o_.gravity));
  w.getSolverInfo().m_numIterations = o_.solver_iterations;
  if (o_.friction_cone) w.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  build_multibody();
  add_colliders();
  for (const auto& g : ground) {
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(g.shape);
    obj->setWorldTransform(bt(g.pose));
    obj->setFriction(o_.ground_friction);
    w.addCollisionObject(obj.get(), kGroundGroup, kRobotGroup);
    impl_->ground.push_back(std::move(obj));
  }
  contacts_.foot_touching.assign(rd_.feet.size(), 0);
  contacts_.foot_normal_force.assign(rd_.feet.size(), 0.0);
}

BulletWorld::~BulletWorld() = default;

void BulletWorld::build_multibody() {
  const int n = link_count();
  impl_->owned_body = std::make_unique<btMultiBody>(n, rd_.body_mass, bt(rd_.body_inertia), o_.fixed_base, false);
  btMultiBody* mb = impl_->owned_body.get();
  for (int i = 0; i < n; ++i) {
    const auto& l = rd_.links[static_cast<std::size_t>(i)];
    const Matrix3d P = l.parent < 0 ? Matrix3d::Identity() : rd_.links[static_cast<std::size_t>(l.parent)].principal;
    const Vector3d parent_com = l.parent < 0 ? rd_.body_com : rd_.links[static_cast<std::size_t>(l.parent)].com;
    const Matrix3d& L = l.principal;
    // Bullet's rotParentToThis maps parent-frame coordinates to this link's frame at q = 0.
    mb->setupRevolute(i, l.mass, bt(l.inertia), l.parent, bt_rotation(L.transpose() * P), bt(Vector3d(L.transpose() * l.axis)),
                      bt(Vector3d(P.transpose() * (l.pivot - parent_com))), bt(Vector3d(L.transpose() * (l.com - l.pivot))), true);
  }
  mb->finalizeMultiDof();
  mb->setLinearDamping(o_.linear_damping);
  mb->setAngularDamping(o_.angular_damping);
  mb->setMaxAppliedImpulse(o_.max_applied_impulse);
  mb->setMaxCoordinateVelocity(o_.max_coordinate_velocity);
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);
  mb->setCanSleep(false);
  impl_->world.addMultiBody(mb);
  impl_->body = mb;
  if (o_.joint_limits)
    for (int i = 0; i < n; ++i) {
      const auto& l = rd_.links[static_cast<std::size_t>(i)];
      auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, i, l.lower, l.upper);
      c->setMaxAppliedImpulse(o_.max_applied_impulse);
      impl_->world.addMultiBodyConstraint(c.get());
      impl_->limits.push_back(std::move(c));
    }
  if (o_.joint_damping > 0)
    for (int i = 0; i < n; ++i) {
      auto c = std::make_unique<JointDampingConstraint>(mb, i, o_.joint_damping);
      impl_->world.addMultiBodyConstraint(c.get());
      impl_->damping.push_back(c.get());
      impl_->limits.push_back(std::move(c));
    }
  for (const auto& f : rd_.feet) {
    const auto& t = rd_.links[static_cast<std::size_t>(f.link)];
    impl_->foot_local.push_back(t.principal.transpose() * (f.point - t.com));
  }
}

void BulletWorld::add_colliders() {
  btMultiBody* mb = impl_->body;
  auto& w = impl_->world;
  auto add = [&](int link, std::unique_ptr<btCompoundShape> shape, double friction) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb, link);
    col->setCollisionShape(shape.get());
    col->setFriction(friction);
    w.addCollisionObject(col.get(), kRobotGroup, kGroundGroup);
    if (link < 0)
      mb->setBaseCollider(col.get());
    else
      mb->getLink(link).m_collider = col.get();
    impl_->collider_link.push_back(link);
    impl_->colliders.push_back(std::move(col));
    impl_->shapes.push_back(std::move(shape));
  };
  {
    auto box = std::make_unique<btBoxShape>(bt(rd_.body_half_extents));
    auto c = std::make_unique<btCompoundShape>();
    c->addChildShape(btTransform(btQuaternion::getIdentity(), bt(Vector3d(-rd_.body_com))), box.get());
    impl_->shapes.push_back(std::move(box));
    add(-1, std::move(c), o_.segment_friction);
  }
  for (int i = 0; i < link_count(); ++i) {
    const auto& l = rd_.links[static_cast<std::size_t>(i)];
    const Matrix3d Lt = l.principal.transpose();
    auto c = std::make_unique<btCompoundShape>();
    bool carries_foot = false;
    for (const auto& f : rd_.feet) carries_foot |= f.link == i;
    // A capsule that ends at the foot would meet the ground before the foot sphere: stop it so
    // its cap ends where the sphere begins. A tarsus is a second capsule, from the tibia's end.
    auto capsule = [&](const Vector3d& from, const Vector3d& to, bool trim_for_foot) {
      const Vector3d full = to - from;
      const double trim = trim_for_foot ? o_.segment_radius + o_.foot_radius : 0.0;
      const Vector3d seg = full.norm() > trim ? Vector3d(full * (1.0 - trim / full.norm())) : Vector3d::Zero();
      if (seg.norm() <= 1e-6) return;
      // btCapsuleShape runs along its local y axis.
      auto cap = std::make_unique<btCapsuleShape>(o_.segment_radius, seg.norm());
      const Vector3d dir = Lt * seg.normalized();
      const Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitY(), dir).toRotationMatrix();
      c->addChildShape(btTransform(bt_rotation(R), bt(Vector3d(Lt * (from + 0.5 * seg - l.com)))), cap.get());
      impl_->shapes.push_back(std::move(cap));
    };
    capsule(l.pivot, l.end, carries_foot && !l.has_tarsus);
    if (l.has_tarsus) capsule(l.end, l.tip, carries_foot);
    bool foot_here = false;
    for (std::size_t f = 0; f < rd_.feet.size(); ++f)
      if (rd_.feet[f].link == i && o_.feet_collide) {
        auto sphere = std::make_unique<btSphereShape>(o_.foot_radius);
        c->addChildShape(btTransform(btQuaternion::getIdentity(), bt(impl_->foot_local[f])), sphere.get());
        impl_->shapes.push_back(std::move(sphere));
        foot_here = true;
      }
    if (c->getNumChildShapes() == 0) continue;
    add(i, std::move(c), foot_here ? o_.foot_friction : o_.segment_friction);
    if (foot_here && o_.foot_stiffness > 0) {
      // Bullet adds both objects' dampings (the ground keeps its default 0.1 N s/m) and combines
      // the stiffnesses in series (the ground's is 1e30): take the ground's share off here.
      const double ground_damping = btCollisionObject().getContactDamping();
      impl_->colliders.back()->setContactStiffnessAndDamping(o_.foot_stiffness, std::max(0.0, o_.foot_damping - ground_damping));
    }
  }
}

// The joint's inverse effective inertia A_i = (M^-1)_ii, the rate one unit of joint impulse gives
// it with the rest of the tree free, from the articulated inertias of the last step.
void BulletWorld::review_joint_damping(double dt) {
  btMultiBody* mb = impl_->body;
  const auto nd = static_cast<std::size_t>(6 + mb->getNumDofs());
  impl_->unit_torque.assign(nd, 0.0);
  impl_->response.assign(nd, 0.0);
  impl_->damping_ratio.resize(static_cast<std::size_t>(link_count()), 0.0);
  const bool all = impl_->reviews++ % kFarReviews == 0;
  for (int i = 0; i < link_count(); ++i) {
    double& ratio = impl_->damping_ratio[static_cast<std::size_t>(i)];
    if (!all && ratio < kFarBelow) continue;
    const std::size_t k = 6 + static_cast<std::size_t>(mb->getLink(i).m_dofOffset);
    impl_->unit_torque[k] = 1;
    mb->calcAccelerationDeltasMultiDof(impl_->unit_torque.data(), impl_->response.data(), impl_->scratch_r, impl_->scratch_dv);
    impl_->unit_torque[k] = 0;
    ratio = o_.joint_damping * dt * impl_->response[k];  // c dt / I
    set_damping_row(i, ratio > kImplicitDampingAbove);
  }
  impl_->steps_since_review = 0;
}

void BulletWorld::set_damping_row(int joint, bool implicit) {
  JointDampingConstraint* d = impl_->damping[static_cast<std::size_t>(joint)];
  if (implicit == d->active()) return;
  d->set_active(implicit);
  if (implicit)
    impl_->world.addMultiBodyConstraint(d);
  else
    impl_->world.removeMultiBodyConstraint(d);
}

void BulletWorld::set_state(const Eigen::Isometry3d& body, std::span<const double> q, std::span<const double> qdot) {
  btMultiBody* mb = impl_->body;
  if (static_cast<int>(q.size()) != link_count()) throw RunError("BulletWorld::set_state: wrong number of joint angles");
  mb->setBasePos(bt(Vector3d(body * rd_.body_com)));
  mb->setWorldToBaseRot(bt_rotation(body.linear().transpose()));
  mb->setBaseVel(btVector3(0, 0, 0));
  mb->setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < link_count(); ++i) {
    mb->setJointPos(i, q[static_cast<std::size_t>(i)]);
    mb->setJointVel(i, qdot.empty() ? 0.0 : qdot[static_cast<std::size_t>(i)]);
  }
  mb->updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_v);
  // A new pose: every joint's damping implicit (always stable) until the first step's review.
  for (int i = 0; i < static_cast<int>(impl_->damping.size()); ++i) set_damping_row(i, true);
  impl_->steps_since_review = kDampingReviewSteps - 1;
  impl_->reviews = 0;  // the first review looks at every joint
}

void BulletWorld::stop_motion() {
  btMultiBody* mb = impl_->body;
  mb->setBaseVel(btVector3(0, 0, 0));
  mb->setBaseOmega(btVector3(0, 0, 0));
  for (int i = 0; i < link_count(); ++i) mb->setJointVel(i, 0.0);
}

void BulletWorld::step(double dt, std::span<const double> joint_torque, const Vector3d& body_force,
                       std::span<const Vector3d> foot_force) {
  btMultiBody* mb = impl_->body;
  mb->clearForcesAndTorques();
  for (int i = 0; i < link_count(); ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const bool explicit_damping = !impl_->damping.empty() && !impl_->damping[ii]->active();
    mb->addJointTorque(i, joint_torque[ii] - (explicit_damping ? o_.joint_damping * mb->getJointVel(i) : 0.0));
  }
  mb->addBaseForce(bt(body_force));
  for (std::size_t f = 0; f < foot_force.size(); ++f) {
    if (foot_force[f].isZero()) continue;
    const int link = rd_.feet[f].link;
    const Vector3d arm = foot_position(static_cast<int>(f)) - link_com(link);
    mb->addLinkForce(link, bt(foot_force[f]));
    mb->addLinkTorque(link, bt(Vector3d(arm.cross(foot_force[f]))));
  }
  impl_->world.stepSimulation(dt, 0, dt);
  read_contacts(dt);
  if (!impl_->damping.empty() && ++impl_->steps_since_review >= kDampingReviewSteps) review_joint_damping(dt);
}

void BulletWorld::read_contacts(double dt) {
  std::fill(contacts_.foot_touching.begin(), contacts_.foot_touching.end(), 0);
  std::fill(contacts_.foot_normal_force.begin(), contacts_.foot_normal_force.end(), 0.0);
  contacts_.parts.clear();
  auto& d = impl_->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const auto* a = btMultiBodyLinkCollider::upcast(pm->getBody0());
    const auto* b = btMultiBodyLinkCollider::upcast(pm->getBody1());
    const bool robot_is_a = a != nullptr;
    const btMultiBodyLinkCollider* col = robot_is_a ? a : b;
    if (!col) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > 1e-4) continue;
      const double force = pt.getAppliedImpulse() / dt;
      const Vector3d at = eig(robot_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      int foot = -1;
      for (std::size_t f = 0; f < rd_.feet.size(); ++f)
        if (rd_.feet[f].link == col->m_link && o_.feet_collide && (at - foot_position(static_cast<int>(f))).norm() < 1.5 * o_.foot_radius)
          foot = static_cast<int>(f);
      if (foot >= 0) {
        contacts_.foot_touching[static_cast<std::size_t>(foot)] = 1;
        contacts_.foot_normal_force[static_cast<std::size_t>(foot)] += force;
      } else {
        contacts_.parts.push_back({col->m_link, force});
      }
    }
  }
}

double BulletWorld::q(int link) const { return impl_->body->getJointPos(link); }
double BulletWorld::qdot(int link) const { return impl_->body->getJointVel(link); }

Eigen::Isometry3d BulletWorld::body_pose() const {
  const btMultiBody* mb = impl_->body;
  const btQuaternion r = mb->getWorldToBaseRot().inverse();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(r.w(), r.x(), r.y(), r.z()).toRotationMatrix();
  t.translation() = eig(mb->getBasePos()) - t.linear() * rd_.body_com;  // the base sits at the body's centre of mass
  return t;
}
Vector3d BulletWorld::body_velocity() const { return eig(impl_->body->getBaseVel()); }
Vector3d BulletWorld::body_angular_velocity() const { return eig(impl_->body->getBaseOmega()); }

// A point given in a link's principal frame, in the world. A link with a collider reads the
// collider's transform, which Bullet sets after every step (and set_state() sets): that frame is
// the link's, and it saves localPosToWorld's walk up the tree, which the divergence check and the
// ground's forces paid for every link at every step.
Vector3d BulletWorld::link_point(int link, const Vector3d& local) const {
  const auto* col = impl_->body->getLink(link).m_collider;
  if (col) return eig(col->getWorldTransform() * bt(local));
  return eig(impl_->body->localPosToWorld(link, bt(local)));
}

Vector3d BulletWorld::link_com(int link) const { return link_point(link, Vector3d::Zero()); }

Vector3d BulletWorld::foot_position(int leg) const {
  const auto f = static_cast<std::size_t>(leg);
  return link_point(rd_.feet[f].link, impl_->foot_local[f]);
}

Vector3d BulletWorld::point_on_link(int link, const Vector3d& p0) const {
  const auto& l = rd_.links[static_cast<std::size_t>(link)];
  return eig(impl_->body->localPosToWorld(link, bt(Vector3d(l.principal.transpose() * (p0 - l.com)))));
}

}  // namespace blaberus::sim
