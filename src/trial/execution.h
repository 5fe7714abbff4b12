// trial: the one execution sequence every grasp goes through once the end effector is at the
// grasp: close the fingers, see what they touch, lift, judge. The scripted holds, the robot
// trial and the dataset's annotation trials all run it; what differs between them (how the
// fingers close, which links count as touching, what ends a trial after closing, how the object
// is lifted, what judges the result) comes in as parameters. Not thread-safe: one World.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/pose.h"
#include "sim/world.h"
#include "trial/judge.h"

namespace orangesim::trial {

// What closing the fingers did.
struct Closing {
  bool touching = false;  // a counted link of the end effector touches the object
  double pushed = 0;      // m the object's root moved while the fingers closed
};

// How a grasp ended: its success, the caller's reason word and a sentence on what was seen.
struct Verdict {
  bool success = false;
  std::string reason, detail;
};

struct GraspSequence {
  std::string object_body = "object";  // the bodies' names in the World
  std::string effector_body;
  // Commands the fingers to close (the gripper's motors, the hand's tendons).
  std::function<void()> close;
  double close_time = 1.5;  // s
  // When set, closing ends early once this finger position (m) has moved by less than
  // still_speed for still_time: the fingers have stopped on the object.
  std::function<double()> finger_position;
  double still_speed = 0.005;  // m/s
  double still_time = 0.05;    // s
  // Which of the end effector's links count as touching the object; empty: every link.
  std::function<bool(const std::string& link)> counts;
  // Looks at the closing: a verdict ends the grasp there (a miss, an object knocked over).
  std::function<std::optional<Verdict>(const Closing&)> after_close;
  // Lifts the object (steps the world), then judges the result.
  std::function<void()> lift;
  std::function<Verdict()> judge;
};

struct Execution {
  Closing closing;
  bool lifted = false;  // the lift ran (nothing ended the grasp after closing)
  Verdict verdict;
};

// Runs `sequence` on `world` from now (the effector at the grasp, the fingers open). A physics
// blow-up throws sim::SimulationError: the callers' records say so in their own words.
Execution executeGrasp(sim::World& world, const sim::Body& object, const GraspSequence& sequence);

// The judge of a scripted hold: the hold judge (judge.h) watching the object in the named
// effector's contact, the effector's tool frame and commanded force read after every step.
struct HoldWatch {
  JudgeSettings settings;
  double table_height = 0.72;  // m
  std::string effector_body;
  std::function<Pose()> tcp;
  std::function<double()> commanded_force;
};

// One line on the log for a phase of a grasp (hold --trace, run --trace): how far the object has
// moved from `start`, where it lies in the tool frame `tcp` (when given), and what touches it,
// with the normal force on each link (N, the last step's). `label` begins the line (a trial's
// name).
void tracePhase(const sim::World& world, const sim::Body& object, const std::string& phase,
                const Eigen::Vector3d& start, const std::optional<Pose>& tcp = std::nullopt,
                const std::string& label = "");

// Runs `sequence` with `watch` as its judge (the sequence's own judge is replaced). The record
// is the judge's; a grasp that ended before the lift has the sequence's reason and detail.
HoldRecord executeAndHold(sim::World& world, const sim::Body& object, GraspSequence sequence,
                          const HoldWatch& watch);

}  // namespace orangesim::trial
