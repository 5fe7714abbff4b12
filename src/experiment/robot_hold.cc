#include "experiment/robot_hold.h"

#include <chrono>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "experiment/hold.h"
#include "experiment/robot_scene.h"
#include "sim/gripper_controller.h"
#include "sim/hand_controller.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::experiment {
namespace {

const char* const kTcp = "gripper_grasping_frame";
constexpr double kOpening = 0.04;  // m per finger

}  // namespace

HoldRecord runRobotGripperHold(const RobotHoldScenario& sc, const std::string& root) {
  const auto wall_start = std::chrono::steady_clock::now();
  sim::World world(sc.physics);
  HoldRecord record;
  try {
    sim::Body& robot = addRobotAtTable(world, root, sc.table_height);
    // With every arm joint at zero the grasp frame points along +x, fingers closing along y; the
    // torso alone sets its height.
    const double tcp_z0 = robot.linkPose(kTcp).translation().z();
    const double torso = sc.table_height + sc.grasp_height - tcp_z0;
    const sim::Joint& lift_joint = robot.joint("torso_lift_joint");
    if (torso < lift_joint.lower || torso + sc.lift > lift_joint.upper) {
      throw Error(fmt::format(
          "robot hold: grasp height {:.3f} m and lift {:.3f} m need the torso at {:.3f} to "
          "{:.3f} m, outside its range [{:.3f}, {:.3f}]",
          sc.grasp_height, sc.lift, torso, torso + sc.lift, lift_joint.lower, lift_joint.upper));
    }
    robot.resetJoint("torso_lift_joint", torso);
    robot.resetJoint("gripper_left_finger_joint", kOpening);
    robot.resetJoint("gripper_right_finger_joint", kOpening);
    world.step();  // updates the link poses for the new joint values
    const Eigen::Vector3d tcp = robot.linkPose(kTcp).translation();
    sim::Body& object =
        world.addBody(sim::loadUrdf(objectUrdfPath(root, sc.object_id)),
                      poseAt(tcp.x(), tcp.y(), sc.table_height + 0.001), false, "object");
    if (sc.object_friction >= 0) object.setLateralFriction(-1, sc.object_friction);

    sim::JointPositionController joints(world, robot, robotServoedJoints());
    sim::ParallelGripperController gripper(world, robot, "gripper_left_finger_joint",
                                           "gripper_right_finger_joint");
    gripper.open(kOpening);
    sim::UnderactuatedHandController hand(world, robot,
                                          sim::UnderactuatedHandController::hey5Actuators());
    world.stepFor(0.5);  // the object settles
    gripper.close();
    world.stepFor(sc.close_time);
    if (world.contacts("object", "robot").empty()) {
      record.reason = "missed";
      record.detail = "no contact between the robot and the object after closing";
    } else {
      // The torso rises at lift_speed; the servo follows its moving target.
      const double steps = std::ceil(sc.lift / sc.lift_speed / world.settings().time_step);
      for (int i = 1; i <= int(steps); ++i) {
        joints.setTarget("torso_lift_joint", torso + sc.lift * i / steps);
        world.step();
      }
      while (joints.maxError() > 1e-3 && world.time() < 60) world.step();
      HoldJudge judge(sc.judge, sc.table_height, "object", "robot");
      record = watchHold(
          judge, world, object, [&] { return robot.linkPose(kTcp); },
          [&] { return gripper.gripForce(); });
    }
  } catch (const sim::SimulationError& e) {
    record = simulationErrorRecord(e);
  }
  stampRecord(record, world, wall_start);
  return record;
}

}  // namespace orangesim::experiment
