// experiment: the robot's standard scene, shared by the robot hold and the robot view: the robot
// at the origin facing +x, fixed base, the table in front of it and the floor under both.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/urdf_loader.h"
#include "sim/world.h"

namespace orangesim::experiment {

// Adds the 1.2 x 0.8 m table (top at `table_height`, centred 0.8 m ahead), the 6 x 6 m floor
// (top at z = 0) and the TIAGo++-like robot ("robot") to `world`; returns the robot.
sim::Body& addRobotAtTable(sim::World& world, const std::string& project_root, double table_height);
// The same with the robot's URDF parsed already (robotUrdfPath), for many trials.
sim::Body& addRobotAtTable(sim::World& world, const sim::UrdfFile& robot, double table_height);
// The robot's URDF under project_root/robots/.
std::string robotUrdfPath(const std::string& project_root);

// The robot's posture before a trial: the torso lifted (0.35 m), both arms folded out beside the
// body, clear of the table and of each other by more than the planner's 1 cm margin at every
// torso height, so that either arm's plan may lower the torso. (At the zero posture the
// stretched arms lie on the table.) Joint name and position (m, rad).
std::vector<std::pair<std::string, double>> robotHomePosture();
// Teleports `robot` to robotHomePosture() (before a trial starts).
void setRobotHome(sim::Body& robot);

// The joints a position controller holds during a trial: torso lift, head pan and tilt, and both
// arms' seven joints (the gripper and the hand have their own controllers).
std::vector<std::string> robotServoedJoints();

}  // namespace orangesim::experiment
