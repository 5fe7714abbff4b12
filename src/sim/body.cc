#include "sim/body.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <fmt/format.h>

#include "core/error.h"
#include "sim/bullet_convert.h"
#include "sim/detail_joint_rows.h"

namespace orangesim::sim {

using internal::toBt;
using internal::toEigen;

bool Body::fixedBase() const { return multibody_->hasFixedBase(); }

int Body::linkIndex(const std::string& link) const {
  const auto it = link_index_.find(link);
  if (it == link_index_.end()) throw Error("body '" + name_ + "' has no link '" + link + "'");
  return it->second;
}

const Joint& Body::joint(const std::string& name) const {
  const auto it = joint_index_.find(name);
  if (it == joint_index_.end()) throw Error("body '" + name_ + "' has no joint '" + name + "'");
  return joints_[it->second];
}

void Body::setServoed(const Joint& joint, bool servoed) {
  for (DampingRow& d : damping_) {
    if (d.joint == &joint) d.servoed = servoed;
  }
}

void Body::updateDamping(double dt, double rest_speed) {
  for (DampingRow& d : damping_) {
    const double v = std::abs(multibody_->getJointVel(d.joint->link));
    const bool active = !d.servoed && v >= rest_speed;
    d.motor->setTarget(0, active ? d.joint->damping * v * dt : 0.0);
  }
}

Pose Body::linkPose(int index) const {
  const btTransform com_world =
      colliders_.at(static_cast<std::size_t>(index + 1))->getWorldTransform();
  return toEigen(com_world) * com_in_link_[static_cast<std::size_t>(index + 1)].inverse();
}

Pose Body::linkPose(const std::string& link) const { return linkPose(linkIndex(link)); }

Eigen::Vector3d Body::centerOfMass(int index) const {
  return toEigen(colliders_.at(static_cast<std::size_t>(index + 1))->getWorldTransform())
      .translation();
}

void Body::scaleMass(double factor) {
  multibody_->setBaseMass(multibody_->getBaseMass() * btScalar(factor));
  multibody_->setBaseInertia(multibody_->getBaseInertia() * btScalar(factor));
  for (int i = 0; i < multibody_->getNumLinks(); ++i) {
    btMultibodyLink& link = multibody_->getLink(i);
    link.m_mass *= btScalar(factor);
    link.m_inertiaLocal *= btScalar(factor);
  }
}

Eigen::Matrix3d Body::baseInertia() const {
  // Bullet integrates the root in its own base frame, where this inertia is diagonal.
  const Eigen::Matrix3d r = toEigen(multibody_->getBaseWorldTransform()).rotation();
  return r * toEigen(multibody_->getBaseInertia()).asDiagonal() * r.transpose();
}

void Body::applyBaseWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  multibody_->addBaseForce(toBt(force));
  multibody_->addBaseTorque(toBt(torque));
}

double Body::mass() const {
  double m = multibody_->getBaseMass();
  for (int i = 0; i < multibody_->getNumLinks(); ++i) m += multibody_->getLinkMass(i);
  return m;
}

double Body::jointPosition(const std::string& name) const {
  const Joint& j = joint(name);
  return j.locked ? j.locked_position : multibody_->getJointPos(j.link);
}

double Body::jointVelocity(const std::string& name) const {
  const Joint& j = joint(name);
  return j.locked ? 0.0 : multibody_->getJointVel(j.link);
}

void Body::resetJoint(const std::string& name, double position, double velocity) {
  const Joint& j = joint(name);
  if (j.locked)
    throw Error(fmt::format("joint '{}' of '{}' is locked at {} and cannot be moved", name, name_,
                            j.locked_position));
  multibody_->setJointPos(j.link, btScalar(position));
  multibody_->setJointVel(j.link, btScalar(velocity));
  btAlignedObjectArray<btQuaternion> r;
  btAlignedObjectArray<btVector3> o;
  multibody_->forwardKinematics(r, o);
  multibody_->updateCollisionObjectWorldTransforms(r, o);
}

Eigen::Vector3d Body::baseLinearVelocity() const { return toEigen(multibody_->getBaseVel()); }

Eigen::AlignedBox3d Body::worldBounds() const {
  Eigen::AlignedBox3d box;
  for (const btMultiBodyLinkCollider* c : colliders_) {
    // Links without geometry carry a tiny sphere that collides with nothing: not part of the body.
    if (c->getBroadphaseHandle() && c->getBroadphaseHandle()->m_collisionFilterMask == 0) continue;
    btVector3 lo, hi;
    c->getCollisionShape()->getAabb(c->getWorldTransform(), lo, hi);
    box.extend(toEigen(lo));
    box.extend(toEigen(hi));
  }
  return box;
}

namespace {

// The lowest world z of `shape` at `pose`: a convex shape's support point along -z, a compound's
// lowest child; other shapes (none in a URDF body) by their bounding box.
double lowestZOf(const btCollisionShape* shape, const btTransform& pose) {
  if (shape->isCompound()) {
    const auto* compound = static_cast<const btCompoundShape*>(shape);
    double lowest = INFINITY;
    for (int i = 0; i < compound->getNumChildShapes(); ++i)
      lowest = std::min(
          lowest, lowestZOf(compound->getChildShape(i), pose * compound->getChildTransform(i)));
    return lowest;
  }
  if (shape->isConvex()) {
    const btVector3 down = pose.getBasis().transpose() * btVector3(0, 0, -1);
    const btVector3 support =
        static_cast<const btConvexShape*>(shape)->localGetSupportingVertex(down);
    return double((pose * support).z());
  }
  btVector3 lo, hi;
  shape->getAabb(pose, lo, hi);
  return double(lo.z());
}

}  // namespace

double Body::lowestZ() const {
  double lowest = INFINITY;
  for (const btMultiBodyLinkCollider* c : colliders_) {
    if (c->getBroadphaseHandle() && c->getBroadphaseHandle()->m_collisionFilterMask == 0) continue;
    lowest = std::min(lowest, lowestZOf(c->getCollisionShape(), c->getWorldTransform()));
  }
  return lowest;
}

btMultiBodyLinkCollider* Body::collider(int link) const {
  return colliders_.at(static_cast<std::size_t>(link + 1));
}

void Body::setLateralFriction(int link, double lateral) {
  collider(link)->setFriction(btScalar(lateral));
}

void Body::setFriction(int link, double lateral, double rolling, double spinning) {
  btMultiBodyLinkCollider* c = collider(link);
  if (lateral >= 0) c->setFriction(btScalar(lateral));
  if (rolling >= 0) c->setRollingFriction(btScalar(rolling));
  if (spinning >= 0) c->setSpinningFriction(btScalar(spinning));
}

}  // namespace orangesim::sim
