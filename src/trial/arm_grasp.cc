#include "trial/arm_grasp.h"

#include "core/units.h"

namespace orangesim::trial {

ArmGraspSettings defaultGraspSettings(scene::Effector e) {
  ArmGraspSettings s;
  if (e == scene::Effector::kGripper) {
    s.pregrasp = 0.20;
    // The dataset's protocol (the pads 2 cm past the surface, 5.5 cm of pad beyond the TCP), the
    // pads kept 1.2 cm above the table: beyond the planner's 1 cm margin.
    s.placement.plane_clearance = 0.012;
    s.placement.pad_width = 0.05;  // the fingers' width (robots/tiago_dual)
  } else {
    s.pregrasp = 0.10;
    s.min_pregrasp = 0.08;
    // The hand's grasp frame is 1 cm in front of the palm: 1 cm past the surface puts the palm
    // on it. The open fingers reach about 3 cm beyond the frame towards the object.
    s.placement.descent = 0.01;
    s.placement.pad_reach = 0.03;
    s.placement.max_opening = 0.2;
    s.placement.plane_clearance = 0.012;
    s.palm_shift = 0.015;
  }
  return s;
}

std::optional<PlacedGrasp> placeForArm(const grasp::GraspRect& rect, const cv::Mat& depth,
                                       const render::Camera& camera, const ArmGraspSettings& s,
                                       double floor_z, std::string& why_not) {
  if (s.min_centre_height > 0) {
    const double d = centreDepth(depth, rect.center.row, rect.center.col);
    if (d > 0 && centrePoint(rect, camera, d).z() < floor_z + s.min_centre_height) {
      why_not = "not_placed: its centre is on the table";
      return std::nullopt;
    }
  }
  GraspPlacement aim = s.aim;
  aim.floor_z = floor_z;
  PlacedGrasp placed;
  if (graspFromRect(rect, depth, camera, s.placement, placed, aim)) return placed;
  why_not = aim.approach == ApproachAxis::kSide
                ? "not_placed: no depth at its centre, or the side wrap's line meets no front"
                : "not_placed: no depth at its centre, or the fingers cannot reach down the "
                  "object";
  return std::nullopt;
}

Pose effectorPose(scene::Effector e, const Pose& gripper_tcp, double palm_shift,
                  double thumb_shift) {
  if (e == scene::Effector::kGripper) return gripper_tcp;
  const Eigen::Matrix3d g = gripper_tcp.rotation();
  Eigen::Matrix3d r;
  r.col(0) = g.col(1);
  r.col(1) = g.col(0);
  r.col(2) = r.col(0).cross(r.col(1));
  Pose p = Pose::Identity();
  p.linear() = r;
  // The frame moves towards +z so that the grasp point, fixed in the world, lies nearer the
  // thumb's edge (-z) of the palm.
  p.translation() = gripper_tcp.translation() + palm_shift * r.col(0) + thumb_shift * r.col(2);
  return p;
}

Pose flipped(const Pose& gripper_tcp) {
  Pose p = gripper_tcp;
  p.linear() = gripper_tcp.rotation() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX());
  return p;
}

}  // namespace orangesim::trial
