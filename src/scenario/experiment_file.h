// scenario: the robot experiment's file (experiments/ycb_per_arm.yaml, experiments/ci/*.yaml):
// which objects and arms, how many trials from which seed, with which model, and every trial
// setting, read into one RobotTrialScenario per arm with every key and value checked.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/config.h"
#include "grasp/decode.h"
#include "scenario/expectations.h"
#include "scene/effector.h"
#include "scene/morphology.h"
#include "trial/robot_trial.h"

namespace orangesim::scenario {

struct RobotExperiment {
  std::string name = "robot_experiment";
  std::vector<std::string> objects;  // folders of objects/
  std::vector<scene::Effector> arms{scene::Effector::kGripper, scene::Effector::kHand};
  int trials = 5;  // per object and arm
  std::uint64_t seed = 1;
  // Each arm's trial settings (the right arm's physics steps at 1 kHz for the hand's light
  // phalanges); object_id is set per trial.
  std::map<scene::Effector, trial::RobotTrialScenario> scenarios;
  std::string model;  // model folder; "" for the shipped default
  // The model's grasps offered to the arms (network pixels): the best of each orientation bin,
  // then each bin's next peaks (orange::Predictor::keepPeaks). The default is the paper's one.
  grasp::PeakOptions proposals;
  // The paper's successes per arm and object (in `objects` order), of paper_trials each.
  std::map<scene::Effector, std::vector<int>> paper;
  int paper_trials = 0;
  // The effectors' morphology: the robot's URDF changed at run time (trial::robotVariant).
  scene::Morphology morphology;
  // What the trials must show (`expect:`; empty when the file has none).
  Expectations expect;
};

// name, objects (ids under objects/), arms (left/gripper, right/hand), trials, seed, model (a
// folder, relative to the file), placement {position [x, y], toward_arm, noise, yaw (rad, or
// "random")}, table {height}, object_friction, object_properties {rolling_friction,
// spinning_friction, mass or mass_scale, scale}, effector_friction (the executing effector's
// grasping links' lateral coefficient), gripper_force (N per finger), settle_time, approach {along:
// ray, axis, normal or side; speed}, grasp {left|right: {pregrasp, min_pregrasp, descent,
// pad_reach, clearance, approach, opening_margin, side_clearance, side_height, side_centring,
// low_pitch, low_clearance, low_from_above, palm_shift, thumb_shift, min_centre_height}}, motion
// {close_time, lift, lift_speed, speed_fraction}, planning {planner, time_limit, resolution,
// simplify, margin, other_arm, check_all}, physics (both arms, then under left: or right: one arm's
// own; the right arm's step is 1 ms unless given), hand, judge, proposals {per_bin, min_distance,
// border (network pixels)}, camera {noise (on unless false), baseline, disparity_sigma,
// disparity_step, edge_jump, edge_width, dropout}, and paper {trials, left: [...], right: [...]}
// (successes per object, in the objects' order), and morphology {gripper {pad_width, pad_length,
// stroke}, hand {phalanx_scale, fingers, palm_width}}: the robot's URDF changed at run time (as
// object_properties.scale changes the objects'; scenario/readers.h). Throws Error naming file,
// line and key. `overrides` (run --set) replace or add values before anything is read, and are
// checked like the file's own.
RobotExperiment loadRobotExperiment(const std::string& path, const std::string& project_root,
                                    const std::vector<ConfigOverride>& overrides = {});

}  // namespace orangesim::scenario
