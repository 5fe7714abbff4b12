// scene: the bimanual robot (robots/tiago_dual/tiago_dual.urdf) as one immutable model, built
// once and shared by every trial and thread: its parsed URDF, the names of the joints and links
// the trial drives or reads, each arm's kinematic chain (torso lift + 7 arm joints, base to tool
// frame), the head's chain, and the home posture. Nothing here changes after construction; each
// trial owns its World, collision checker and controllers.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "plan/kinematics.h"
#include "scene/effector.h"
#include "sim/urdf_loader.h"

namespace orangesim::scene {

// Names in the robot's URDF.
namespace robot {
inline constexpr const char* kRootLink = "base_footprint";
inline constexpr const char* kCameraLink = "head_camera_optical_frame";  // the head camera's optics
inline constexpr const char* kTorsoJoint = "torso_lift_joint";
inline constexpr const char* kHeadPanJoint = "head_1_joint";
inline constexpr const char* kHeadTiltJoint = "head_2_joint";
inline constexpr const char* kBody = "robot";  // its body's name in a World
}  // namespace robot

class RobotModel {
 public:
  // Parses the robot's URDF under project_root/robots/ and builds its chains; throws Error for a
  // bad URDF or a chain it lacks.
  explicit RobotModel(const std::string& project_root);
  // The robot of a parsed URDF: a morphology variant of the shipped one (scene/morphology.h).
  explicit RobotModel(sim::UrdfFile urdf);

  // The robot's URDF under project_root/robots/.
  static std::string urdfPath(const std::string& project_root);

  const sim::UrdfFile& urdf() const { return urdf_; }
  // The gripper's stroke per finger (m): its finger joints' upper limit.
  double gripperStroke() const { return gripper_stroke_; }
  // Torso lift and the seven joints of the arm that carries `e`, from the base to its tool frame.
  const plan::KinematicChain& armChain(Effector e) const;

  // The pan and tilt (rad) that point the head camera's optical axis at `target` (world) with
  // the torso at `torso` (m), within the joints' limits (clamped there when the target lies
  // beyond).
  std::pair<double, double> headAt(double torso, const Eigen::Vector3d& target) const;

  // The posture before a trial: the torso lifted (0.35 m), both arms folded out beside the body,
  // clear of the table and of each other by more than the planner's 1 cm margin at every torso
  // height, so that either arm's plan may lower the torso. (At the zero posture the stretched
  // arms lie on the table.) Joint name and position (m, rad), in the order they are set.
  const std::vector<std::pair<std::string, double>>& homePosture() const { return home_; }
  // The joints a position controller holds during a trial: torso lift, head pan and tilt, and
  // both arms' seven joints (the gripper and the hand have their own controllers).
  const std::vector<std::string>& servoedJoints() const { return servoed_; }
  // The moving joints of the arm that carries `e` and of `e` itself (its seven joints and the
  // fingers' or phalanges' below them, not the torso's): what a trial of the other arm locks.
  const std::vector<std::string>& armAndEffectorJoints(Effector e) const;

 private:
  sim::UrdfFile urdf_;
  double gripper_stroke_ = 0;
  std::map<Effector, plan::KinematicChain> arms_;
  plan::KinematicChain head_;
  std::vector<std::pair<std::string, double>> home_;
  std::vector<std::string> servoed_;
  std::map<Effector, std::vector<std::string>> arm_and_effector_;
};

}  // namespace orangesim::scene
