#include "scene/robot_model.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>
#include <Eigen/QR>

#include "core/error.h"

namespace orangesim::scene {
namespace {

std::vector<std::pair<std::string, double>> homeOf() {
  // Found by a seeded search over joint values 0.15 rad inside the limits, with the torso up:
  // the tool beside the body (0.15-0.22 m ahead, 0.44 m aside, 0.8 m up), clear of the table and
  // of the other arm at every torso height from 0.35 m down to 0 (checked every centimetre,
  // since either arm's plan may lower the torso), with the smallest joint angles.
  const double left[7] = {0.866, -0.719, 0.025, 2.010, -0.085, 1.210, 0.017};
  const double right[7] = {-0.889, -0.689, 0.253, 1.940, -0.226, 1.109, -0.404};
  std::vector<std::pair<std::string, double>> posture{{robot::kTorsoJoint, 0.35}};
  for (int k = 0; k < 7; ++k) posture.push_back({fmt::format("arm_left_{}_joint", k + 1), left[k]});
  for (int k = 0; k < 7; ++k)
    posture.push_back({fmt::format("arm_right_{}_joint", k + 1), right[k]});
  return posture;
}

std::vector<std::string> servoedOf() {
  std::vector<std::string> joints{robot::kTorsoJoint, robot::kHeadPanJoint, robot::kHeadTiltJoint};
  for (const char* side : {"left", "right"}) {
    for (int k = 1; k <= 7; ++k) joints.push_back(fmt::format("arm_{}_{}_joint", side, k));
  }
  return joints;
}

// The moving joints of the subtree that hangs from joint `first`, itself included.
std::vector<std::string> movingJointsBelow(const sim::UrdfFile& urdf, const std::string& first) {
  std::vector<std::string> out;
  std::vector<urdf::JointConstSharedPtr> todo{urdf.model->getJoint(first)};
  while (!todo.empty()) {
    const urdf::JointConstSharedPtr j = todo.back();
    todo.pop_back();
    if (j->type != urdf::Joint::FIXED) out.push_back(j->name);
    for (const auto& c : urdf.model->getLink(j->child_link_name)->child_joints) todo.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string RobotModel::urdfPath(const std::string& project_root) {
  return project_root + "/robots/tiago_dual/tiago_dual.urdf";
}

RobotModel::RobotModel(const std::string& project_root)
    : RobotModel(sim::loadUrdf(urdfPath(project_root))) {}

RobotModel::RobotModel(sim::UrdfFile urdf)
    : urdf_(std::move(urdf)),
      head_(plan::KinematicChain::fromUrdf(urdf_, robot::kRootLink, robot::kCameraLink)),
      home_(homeOf()),
      servoed_(servoedOf()) {
  const auto finger = urdf_.model->getJoint(kLeftFingerJoint);
  if (!finger || !finger->limits)
    throw fileError(urdf_.path, 0, std::string("no joint '") + kLeftFingerJoint + "' with limits");
  gripper_stroke_ = finger->limits->upper;
  for (Effector e : {Effector::kGripper, Effector::kHand}) {
    arms_.emplace(e, plan::KinematicChain::fromUrdf(urdf_, robot::kRootLink, tcpLink(e)));
    // The chain's first joint is the torso's; the arm's own start after it.
    arm_and_effector_[e] = movingJointsBelow(urdf_, arms_.at(e).joints().at(1).name);
  }
}

const plan::KinematicChain& RobotModel::armChain(Effector e) const { return arms_.at(e); }

const std::vector<std::string>& RobotModel::armAndEffectorJoints(Effector e) const {
  return arm_and_effector_.at(e);
}

std::pair<double, double> RobotModel::headAt(double torso, const Eigen::Vector3d& target) const {
  const plan::KinematicChain& chain = head_;
  plan::JointVector q = plan::JointVector::Zero(chain.dof());
  q[0] = torso;
  const plan::JointVector lo = chain.lowerLimits(), hi = chain.upperLimits();
  // The target's normalised image coordinates (x/z, y/z in the optical frame) go to zero.
  auto offset = [&](const plan::JointVector& v) {
    const Eigen::Vector3d p = chain.forward(v).inverse() * target;
    return Eigen::Vector2d(p.x() / std::max(p.z(), 1e-3), p.y() / std::max(p.z(), 1e-3));
  };
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d e = offset(q);
    if (e.norm() < 1e-6) break;
    Eigen::Matrix2d j;
    for (int k = 0; k < 2; ++k) {
      plan::JointVector d = q;
      d[k + 1] += 1e-6;
      j.col(k) = (offset(d) - e) / 1e-6;
    }
    const Eigen::Vector2d step = j.colPivHouseholderQr().solve(-e);
    for (int k = 0; k < 2; ++k) q[k + 1] = std::clamp(q[k + 1] + step[k], lo[k + 1], hi[k + 1]);
  }
  return {q[1], q[2]};
}

}  // namespace orangesim::scene
