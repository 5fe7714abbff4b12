// scene: the robot's standard scene as a sim::SceneDescription, for every robot world (the robot
// trial, the robot hold, the robot view): the robot at the origin facing +x with a fixed base,
// the table in front of it, the floor under both, and the object standing on the table.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/pose.h"
#include "scene/robot_model.h"
#include "sim/scene.h"
#include "sim/world_settings.h"

namespace orangesim::scene {

inline constexpr double kTableLength = 1.2, kTableWidth = 0.8, kTableThickness = 0.04;  // m
inline constexpr double kTableCenterX = 0.8;  // m ahead of the robot
inline constexpr const char* kObjectBody = "object";

// The table (top at `table_height`), the 6 x 6 m floor (top at z = 0) and the robot ("robot") at
// the origin with `joints` set (name, position in m or rad), stepped with `physics`. The floor
// catches what falls off the table, so the judge sees it land instead of falling without end.
sim::SceneDescription robotAtTable(const RobotModel& robot, double table_height,
                                   const std::vector<std::pair<std::string, double>>& joints,
                                   const sim::WorldSettings& physics = {});

// The URDF of object `id` (a folder of project_root/objects/).
std::string objectUrdfPath(const std::string& project_root, const std::string& id);

// The object of URDF `urdf` standing on the table top (1 mm above it) at world (x, y), turned by
// `yaw` (rad) about the vertical; `friction` >= 0 overrides its lateral friction.
sim::SceneBody objectOnTable(const std::string& urdf, double x, double y, double yaw,
                             double table_height, double friction = -1);

}  // namespace orangesim::scene
