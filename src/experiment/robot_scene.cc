#include "experiment/robot_scene.h"

#include <fmt/format.h>

#include "sim/urdf_loader.h"

namespace orangesim::experiment {

std::string robotUrdfPath(const std::string& root) {
  return root + "/robots/tiago_dual/tiago_dual.urdf";
}

sim::Body& addRobotAtTable(sim::World& world, const sim::UrdfFile& robot, double table_height) {
  world.addStaticBox("table", {1.2, 0.8, 0.04}, poseAt(0.8, 0, table_height - 0.02));
  // The floor catches what falls off the table, so the judge sees it land instead of falling
  // without end. The base's underside is 5 cm above it, outside the planner's margin. Grey, so
  // that the table stands out in pictures.
  world.addStaticBox("floor", {6, 6, 0.02}, poseAt(0, 0, -0.01), 1.0,
                     Eigen::Vector4f(0.35f, 0.35f, 0.37f, 1.0f));
  return world.addBody(robot, Pose::Identity(), true, "robot");
}

sim::Body& addRobotAtTable(sim::World& world, const std::string& root, double table_height) {
  return addRobotAtTable(world, sim::loadUrdf(robotUrdfPath(root)), table_height);
}

std::vector<std::pair<std::string, double>> robotHomePosture() {
  // Found by a seeded search over joint values 0.15 rad inside the limits, with the torso up:
  // the tool beside the body (0.15-0.22 m ahead, 0.44 m aside, 0.8 m up), clear of the table and
  // of the other arm at every torso height from 0.35 m down to 0 (checked every centimetre,
  // since either arm's plan may lower the torso), with the smallest joint angles.
  const double left[7] = {0.866, -0.719, 0.025, 2.010, -0.085, 1.210, 0.017};
  const double right[7] = {-0.889, -0.689, 0.253, 1.940, -0.226, 1.109, -0.404};
  std::vector<std::pair<std::string, double>> posture{{"torso_lift_joint", 0.35}};
  for (int k = 0; k < 7; ++k) posture.push_back({fmt::format("arm_left_{}_joint", k + 1), left[k]});
  for (int k = 0; k < 7; ++k)
    posture.push_back({fmt::format("arm_right_{}_joint", k + 1), right[k]});
  return posture;
}

void setRobotHome(sim::Body& robot) {
  for (const auto& [joint, position] : robotHomePosture()) robot.resetJoint(joint, position);
}

std::vector<std::string> robotServoedJoints() {
  std::vector<std::string> joints{"torso_lift_joint", "head_1_joint", "head_2_joint"};
  for (const char* side : {"left", "right"}) {
    for (int k = 1; k <= 7; ++k) joints.push_back(fmt::format("arm_{}_{}_joint", side, k));
  }
  return joints;
}

}  // namespace orangesim::experiment
