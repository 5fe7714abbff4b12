#include "trial/robot_hold.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "scene/robot_scene.h"
#include "sim/gripper_controller.h"
#include "sim/hand_controller.h"
#include "sim/joint_controller.h"
#include "sim/scene.h"
#include "sim/ycb_object.h"
#include "trial/execution.h"

namespace orangesim::trial {
namespace {

using scene::robot::kTorsoJoint;
constexpr double kOpening = 0.04;  // m per finger

// The torso position (m) that puts the gripper's grasp frame at the grasp height, the robot's
// arm joints at zero (the grasp frame points along +x there, the fingers closing along y).
double torsoFor(const RobotHoldScenario& sc, sim::Body& robot, const char* tcp) {
  const double tcp_z0 = robot.linkPose(tcp).translation().z();
  const double torso = sc.table_height + sc.grasp_height - tcp_z0;
  const sim::Joint& lift_joint = robot.joint(kTorsoJoint);
  if (torso < lift_joint.lower || torso + sc.lift > lift_joint.upper) {
    throw Error(fmt::format(
        "robot hold: grasp height {:.3f} m and lift {:.3f} m need the torso at {:.3f} to "
        "{:.3f} m, outside its range [{:.3f}, {:.3f}]",
        sc.grasp_height, sc.lift, torso, torso + sc.lift, lift_joint.lower, lift_joint.upper));
  }
  return torso;
}

HoldRecord holdOnce(const RobotHoldScenario& sc, const scene::RobotModel& model,
                    const std::string& root, sim::World& world) {
  const char* tcp = scene::tcpLink(scene::Effector::kGripper);
  sim::Body& robot = world.body(scene::robot::kBody);
  const double torso = torsoFor(sc, robot, tcp);
  robot.resetJoint(kTorsoJoint, torso);
  robot.resetJoint(scene::kLeftFingerJoint, kOpening);
  robot.resetJoint(scene::kRightFingerJoint, kOpening);
  world.step();  // updates the link poses for the new joint values
  // The object stands between the fingers, where they are after the step.
  const Eigen::Vector3d at = robot.linkPose(tcp).translation();
  const sim::SceneBody object_body =
      scene::objectOnTable(scene::objectUrdfPath(root, sc.object_id), at.x(), at.y(), 0,
                           sc.table_height, sc.object_friction);
  sim::Body& object = sim::addSceneBody(world, object_body, sim::loadObjectUrdf(object_body.urdf));

  sim::JointPositionController joints(world, robot, model.servoedJoints());
  sim::ParallelGripperController gripper(world, robot, scene::kLeftFingerJoint,
                                         scene::kRightFingerJoint);
  gripper.open(kOpening);
  sim::UnderactuatedHandController hand(world, robot,
                                        sim::UnderactuatedHandController::hey5ActuatorsOf(robot));
  world.stepFor(0.5);  // the object settles

  GraspSequence g;
  g.effector_body = scene::robot::kBody;
  g.close = [&] { gripper.close(); };
  g.close_time = sc.close_time;
  g.after_close = [&](const Closing& c) -> std::optional<Verdict> {
    if (c.touching) return std::nullopt;
    return Verdict{false, "missed", "no contact between the robot and the object after closing"};
  };
  g.lift = [&] {
    // The torso rises at lift_speed; the servo follows its moving target.
    const double steps = std::ceil(sc.lift / sc.lift_speed / world.settings().time_step);
    for (int i = 1; i <= int(steps); ++i) {
      joints.setTarget(kTorsoJoint, torso + sc.lift * i / steps);
      world.step();
    }
    while (joints.maxError() > 1e-3 && world.time() < 60) world.step();
  };
  const HoldWatch watch{sc.judge, sc.table_height, scene::robot::kBody,
                        [&] { return robot.linkPose(tcp); }, [&] { return gripper.gripForce(); }};
  return executeAndHold(world, object, g, watch);
}

}  // namespace

HoldRecord runRobotGripperHold(const RobotHoldScenario& sc, const scene::RobotModel& robot,
                               const std::string& project_root) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The arms at zero: the robot's hold reaches straight ahead.
  const std::unique_ptr<sim::World> world =
      sim::SceneModel(scene::robotAtTable(robot, sc.table_height, {}, sc.physics)).build();
  return recordHold(*world, wall_start, [&] { return holdOnce(sc, robot, project_root, *world); });
}

}  // namespace orangesim::trial
