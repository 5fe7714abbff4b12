// scenario: the hold scenario files (experiments/hold/*.yaml) and the robot's scene files
// (experiments/render/*.yaml): a free end effector's scripted hold, the whole robot's hold
// (`effector: robot_gripper`) and the robot looking at an object (`effector: robot_view`), each
// read into its trial's struct with every key and value checked.
#pragma once

#include <string>

#include "core/config.h"
#include "scene/robot_view.h"
#include "trial/hold.h"
#include "trial/robot_hold.h"

namespace orangesim::scenario {

// A free end effector's hold: name, object (an id under project_root/objects/ or a path to a
// URDF, relative to the file), object_position [x, y], object_yaw, object_friction,
// object_properties {rolling_friction, spinning_friction, mass or mass_scale}, effector_friction
// (the grasping links' lateral coefficient), gripper_force (N per finger), contacts
// {object/LINK or effector/LINK: {lateral, rolling, spinning}}, effector (gripper or hand),
// morphology (scenario/readers.h), grasp {position, approach, axis}, table {height, center, size,
// friction}, motion {pregrasp, approach_speed, opening, close_time, lift, lift_speed}, physics,
// judge, hand. Throws Error naming file, line and key (or the `--set` key of an override).
trial::HoldScenario loadHoldScenario(const std::string& path, const std::string& project_root,
                                     const std::vector<ConfigOverride>& overrides = {});
trial::HoldScenario parseHoldScenario(const Config& c, const std::string& project_root);

// A whole-robot hold scenario: `effector: robot_gripper`, with object (an id under objects/),
// grasp_height, object_friction, table {height}, motion {close_time, lift, lift_speed}, physics
// and judge.
bool isRobotHoldScenario(const Config& c);
trial::RobotHoldScenario parseRobotHoldScenario(const Config& c, const std::string& project_root);

// The robot looking at an object on the table: `effector: robot_view`, with object (an id under
// objects/), object_position [x, y], object_yaw, table {height}, joints {NAME: position} (added
// to the defaults) and settle_time.
bool isRobotViewScenario(const Config& c);
scene::RobotViewScenario parseRobotViewScenario(const Config& c, const std::string& project_root);

}  // namespace orangesim::scenario
