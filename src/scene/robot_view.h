// scene: the robot standing at the table with one object on it, looking at it: what the head
// camera sees before a grasp. The robot stands at the origin facing +x, the table (top at
// table_height) in front, the object on the table; every joint is servoed at the scenario's
// positions while the scene settles.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "scene/robot_model.h"
#include "sim/world.h"

namespace orangesim::scene {

struct RobotViewScenario {
  std::string name = "robot_view";
  std::string object_id = "001_chips_can";
  Eigen::Vector2d object_position{0.7, 0.0};  // m on the table (world x, y)
  double object_yaw = 0;                      // rad about the vertical
  double table_height = 0.72;                 // m, top surface
  // Joint positions (rad or m); the defaults look down at the table with the arms hanging.
  std::map<std::string, double> joints{{robot::kTorsoJoint, 0.2},
                                       {robot::kHeadTiltJoint, -0.6},
                                       {"arm_left_2_joint", 1.5},
                                       {"arm_right_2_joint", 1.5}};
  double settle_time = 0.5;  // s
};

// The settled world; throws Error for an unknown object or joint, or a position outside a
// joint's limits.
std::unique_ptr<sim::World> buildRobotView(const RobotViewScenario& scenario,
                                           const RobotModel& robot,
                                           const std::string& project_root);

}  // namespace orangesim::scene
