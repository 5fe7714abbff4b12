// trial: after a hold that held, how much more the grasp takes. The object is shaken along and
// about each world axis — the inertial load that shaking the hand rigidly would put on it, a
// force m A w^2 sin(w t) or a torque (I theta) w^2 sin(w t), so that it works alike for a free
// effector and for the robot's arm — and then pulled straight down with a force that grows until
// the object slips in the hand. What it resisted is a margin, where the hold is only yes or no.
#pragma once

#include <functional>
#include <string>

#include "core/pose.h"
#include "sim/world.h"

namespace orangesim::trial {

struct DisturbanceSettings {
  bool enabled = false;
  double shake_amplitude = 0.01;  // m along each axis
  double shake_angle = 0.1;       // rad about each axis
  double shake_frequency = 2.0;   // Hz
  int shake_cycles = 2;           // per axis
  double pull_rate = 5.0;         // N/s the downward pull grows by
  double pull_max = 40.0;         // N: the pull stops here (the hold took it all)
};

struct DisturbanceRecord {
  bool ran = false;
  int shakes_survived = 0;   // of 6: x, y, z, then about x, y, z, in that order
  std::string shake_failed;  // the shake it slipped in ("x" ... "rz"), "" for none
  // N of downward pull (beyond the object's weight) when it slipped; pull_max when it did not
  // slip (then pull_held_max); 0 when a shake had already shaken it loose.
  double pull_resisted = 0;
  bool pull_held_max = false;
};

// Shakes and pulls `object` (its body in `world`), judging slip against `tcp` (the hand's grasp
// frame): more than `slip_tolerance` (m) of displacement in the hand, or its lowest point below
// `min_height` (m, world z), ends a phase. Steps the world; a physics blow-up throws
// sim::SimulationError.
DisturbanceRecord disturb(sim::World& world, sim::Body& object, const std::function<Pose()>& tcp,
                          const DisturbanceSettings& settings, double slip_tolerance,
                          double min_height);

}  // namespace orangesim::trial
