#include "experiment/robot_view.h"

#include <fmt/format.h>

#include "core/error.h"
#include "experiment/hold.h"
#include "experiment/robot_scene.h"
#include "sim/joint_controller.h"

namespace orangesim::experiment {

std::unique_ptr<sim::World> buildRobotView(const RobotViewScenario& sc, const std::string& root) {
  auto world = std::make_unique<sim::World>();
  sim::Body& robot = addRobotAtTable(*world, root, sc.table_height);
  for (const auto& [name, position] : sc.joints) {
    const sim::Joint& j = robot.joint(name);  // throws for an unknown joint
    if (position < j.lower || position > j.upper)
      throw Error(fmt::format("robot view: {} = {:.3f} is outside its limits [{:.3f}, {:.3f}]",
                              name, position, j.lower, j.upper));
    robot.resetJoint(name, position);
  }
  Pose object_pose =
      poseAt(sc.object_position.x(), sc.object_position.y(), sc.table_height + 0.001);
  object_pose.rotate(Eigen::AngleAxisd(sc.object_yaw, Eigen::Vector3d::UnitZ()));
  world->addBody(sim::loadUrdf(objectUrdfPath(root, sc.object_id)), object_pose, false, "object");
  sim::JointPositionController servos(*world, robot, robotServoedJoints());
  world->stepFor(sc.settle_time);
  return world;
}

}  // namespace orangesim::experiment
