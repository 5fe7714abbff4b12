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

// `p` moved by `world_offset` (m, in the frame p maps into), its rotation unchanged.
inline Pose shifted(const Pose& p, const Eigen::Vector3d& world_offset) {
  Pose q = p;
  q.translation() += world_offset;
  return q;
}

}  // namespace orangesim
