#include "scene/robot_view.h"

#include <fmt/format.h>

#include "core/error.h"
#include "scene/robot_scene.h"
#include "sim/joint_controller.h"
#include "sim/scene.h"

namespace orangesim::scene {

std::unique_ptr<sim::World> buildRobotView(const RobotViewScenario& sc, const RobotModel& robot,
                                           const std::string& root) {
  // Every joint named is reset as the world is built (an unknown one is an error there).
  sim::SceneDescription d =
      robotAtTable(robot, sc.table_height,
                   std::vector<std::pair<std::string, double>>(sc.joints.begin(), sc.joints.end()));
  d.bodies.push_back(objectOnTable(objectUrdfPath(root, sc.object_id), sc.object_position.x(),
                                   sc.object_position.y(), sc.object_yaw, sc.table_height));
  std::unique_ptr<sim::World> world = sim::SceneModel(d).build();
  for (const auto& [name, position] : sc.joints) {
    const sim::Joint& j = world->body(robot::kBody).joint(name);
    if (position < j.lower || position > j.upper)
      throw Error(fmt::format("robot view: {} = {:.3f} is outside its limits [{:.3f}, {:.3f}]",
                              name, position, j.lower, j.upper));
  }
  sim::JointPositionController servos(*world, world->body(robot::kBody), robot.servoedJoints());
  world->stepFor(sc.settle_time);
  return world;
}

}  // namespace orangesim::scene
