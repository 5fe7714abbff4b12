// core: rigid transforms in metres and radians (Eigen), the one pose type of orangesim.
#pragma once

#include <Eigen/Geometry>

namespace orangesim {

// A rigid transform: T_a_b maps points in frame b to frame a. Translation in metres.
using Pose = Eigen::Isometry3d;

// A pure translation (m).
inline Pose poseAt(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translate(Eigen::Vector3d(x, y, z));
  return p;
}

// From a translation (m) and roll-pitch-yaw (rad, fixed axes x then y then z, as URDF's rpy).
inline Pose poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Pose p = Pose::Identity();
  p.translate(xyz);
  p.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  return p;
}

}  // namespace orangesim
