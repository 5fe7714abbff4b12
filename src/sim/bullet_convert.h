// sim (internal): conversions between Eigen/urdfdom types and Bullet's, at the library's edge;
// plan/ uses them too, where it places the world's shapes itself.
#pragma once

#include <LinearMath/btTransform.h>
#include <urdf_model/pose.h>

#include "core/pose.h"

namespace orangesim::sim::internal {

inline btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btTransform toBt(const Pose& p) {
  const Eigen::Quaterniond q(p.rotation());
  return btTransform(
      btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
      toBt(Eigen::Vector3d(p.translation())));
}

inline Pose toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Pose p = Pose::Identity();
  p.translate(toEigen(t.getOrigin()));
  p.rotate(Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
  return p;
}

inline Pose toEigen(const urdf::Pose& p) {
  Pose t = Pose::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return t;
}

inline btTransform toBt(const urdf::Pose& p) {
  return btTransform(
      btQuaternion(btScalar(p.rotation.x), btScalar(p.rotation.y), btScalar(p.rotation.z),
                   btScalar(p.rotation.w)),
      btVector3(btScalar(p.position.x), btScalar(p.position.y), btScalar(p.position.z)));
}

inline btVector3 toBt(const urdf::Vector3& v) {
  return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z));
}

}  // namespace orangesim::sim::internal
