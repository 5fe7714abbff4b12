#include "experiment/robot_scene.h"

#include <fmt/format.h>

#include "sim/urdf_loader.h"

namespace orangesim::experiment {

sim::Body& addRobotAtTable(sim::World& world, const std::string& root, double table_height) {
  world.addStaticBox("table", {1.2, 0.8, 0.04}, poseAt(0.8, 0, table_height - 0.02));
  return world.addBody(sim::loadUrdf(root + "/robots/tiago_dual/tiago_dual.urdf"), Pose::Identity(),
                       true, "robot");
}

std::vector<std::string> robotServoedJoints() {
  std::vector<std::string> joints{"torso_lift_joint", "head_1_joint", "head_2_joint"};
  for (const char* side : {"left", "right"}) {
    for (int k = 1; k <= 7; ++k) joints.push_back(fmt::format("arm_{}_{}_joint", side, k));
  }
  return joints;
}

}  // namespace orangesim::experiment
