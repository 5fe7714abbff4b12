// experiment: scenario files (YAML) to scenario structs, and trial records to JSON; the one place
// where file formats meet the experiment types.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/config.h"
#include "experiment/hold.h"
#include "experiment/robot_experiment.h"
#include "experiment/robot_hold.h"
#include "experiment/robot_view.h"
#include "render/camera.h"

namespace orangesim::experiment {

// physics: {time_step, substeps, solver_iterations, contact_erp, friction_erp, global_cfm,
// linear_slop, warm_start, split_impulse, friction_anchors, multipoint_iterations,
// collision_margin, max_linear_speed, max_angular_speed, max_penetration}
sim::WorldSettings readPhysics(const Config& c, sim::WorldSettings defaults = {});

// A hold scenario (experiments/hold/*.yaml); objects are ids under project_root/objects/ or
// paths to URDFs (relative to the scenario file). Throws Error naming file, line and key.
HoldScenario loadHoldScenario(const std::string& path, const std::string& project_root);
HoldScenario parseHoldScenario(const Config& c, const std::string& project_root);

// judge: {hold_time, margin, slip_tolerance, contact_grace}
JudgeSettings readJudge(const Config& c);

// A whole-robot hold scenario: `effector: robot_gripper`, with object (an id under objects/),
// grasp_height, object_friction, table {height}, motion {close_time, lift, lift_speed}, physics
// and judge.
bool isRobotHoldScenario(const Config& c);
RobotHoldScenario parseRobotHoldScenario(const Config& c, const std::string& project_root);

// A scenario's `camera` section: {width, height, fov_deg (horizontal) or fx, fy, cx, cy, near,
// far} (defaults: ROBOT.md's head camera) and, for a free camera, {position, look_at} (world, m).
struct SceneCamera {
  render::CameraIntrinsics intrinsics = render::astraIntrinsics();
  std::optional<Eigen::Vector3d> position, look_at;
};
SceneCamera readSceneCamera(const Config& c);

// The robot looking at an object on the table: `effector: robot_view`, with object (an id under
// objects/), object_position [x, y], object_yaw, table {height}, joints {NAME: position} (added
// to the defaults) and settle_time.
bool isRobotViewScenario(const Config& c);
RobotViewScenario parseRobotViewScenario(const Config& c, const std::string& project_root);

nlohmann::json toJson(const HoldRecord& r);

// The robot experiment (experiments/ycb_per_arm.yaml): name, objects (ids under objects/), arms
// (left/gripper, right/hand), trials, seed, model (a folder, relative to the file), placement
// {position [x, y], noise, yaw (rad, or "random")}, table {height}, object_friction,
// settle_time, approach {along: ray or axis, speed}, grasp {left|right: {pregrasp, descent,
// pad_reach, clearance}}, motion {close_time, lift, lift_speed, speed_fraction}, planning
// {planner, time_limit, resolution, simplify, margin}, physics (both arms; the right arm's step
// is 1 ms unless given), hand, judge, and paper {trials, left: [...], right: [...]} (successes
// per object, in the objects' order). Throws Error naming file, line and key.
RobotExperiment loadRobotExperiment(const std::string& path, const std::string& project_root);

// One robot trial's record as a trials.jsonl line, and the part of it a summary reads back.
nlohmann::json toJson(const RobotTrialRecord& r);
TrialResult trialResultFromJson(const nlohmann::json& j);

// The rotation whose `primary` column is `a` and whose `secondary` column is `b` made
// orthogonal to it (right-handed); throws Error naming `what` when they are parallel or zero.
Eigen::Matrix3d frameFromAxes(const Eigen::Vector3d& a, int primary, const Eigen::Vector3d& b,
                              int secondary, const std::string& what);

}  // namespace orangesim::experiment
