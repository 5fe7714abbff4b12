// trial: a scripted hold by the whole robot. The left arm at its zero pose reaches straight
// ahead, the torso puts the gripper at the grasp height, the object stands between the open
// fingers, the gripper closes, the torso lifts it and the judge watches the hold. Every joint of
// the robot is under control meanwhile (torso, head, both arms, gripper, hand), so this is what a
// hold costs in the robot experiment.
#pragma once

#include <string>

#include "scene/robot_model.h"
#include "sim/world_settings.h"
#include "trial/judge.h"

namespace orangesim::trial {

struct RobotHoldScenario {
  std::string name = "robot_hold";
  std::string object_id = "001_chips_can";  // a folder of objects/
  double grasp_height = 0.12;               // m: the gripper's grasp frame above the table top
  double table_height = 0.72;               // m, top surface
  double lift = 0.2;                        // m, by the torso
  double lift_speed = 0.05;                 // m/s, within the torso's velocity limit
  double close_time = 1.5;                  // s
  double object_friction = -1;              // lateral, overrides the URDF's when >= 0
  sim::WorldSettings physics;
  JudgeSettings judge;
};

// Runs one hold; a physics blow-up is a "sim error" record, never an exception. Throws Error
// for a grasp height the torso cannot reach.
HoldRecord runRobotGripperHold(const RobotHoldScenario& scenario, const scene::RobotModel& robot,
                               const std::string& project_root);

}  // namespace orangesim::trial
