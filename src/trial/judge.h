// trial: the hold judge — after the lift, the object must stay above the table by a margin
// and in contact with the end effector for the whole hold time. It watches a world step by step
// and says why a hold failed.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "core/pose.h"
#include "sim/world.h"
#include "trial/disturbance.h"

namespace orangesim::trial {

struct JudgeSettings {
  double hold_time = 10.0;  // s
  double margin = 0.05;     // m: lowest point of the object above the table top
  double slip_tolerance =
      0.01;  // m: object displacement relative to the end effector counted as slip
  double contact_grace = 0.1;  // s without contact tolerated (a contact flickering off)
  // After a hold that held: shakes and a growing pull (disturbance.h); off unless enabled.
  DisturbanceSettings disturbance;
};

// What one hold trial measured. reason: "held", "missed", "squeezed out", "slipped",
// "dropped" or "sim error".
struct HoldRecord {
  bool held = false;
  std::string reason;
  std::string detail;          // the simulation error's message, or what the judge saw
  double held_for = 0;         // s the object stayed up during the hold phase
  double slip = 0;             // m, largest displacement relative to the end effector
  double mean_contacts = 0;    // contact points between object and end effector, mean over the hold
  double grip_force = 0;       // N, mean of the summed contact normal forces over the hold
  double commanded_force = 0;  // N, the gripper motors' mean force (0 for the hand)
  double lift_height = 0;      // m, lowest point of the object above the table when the hold began
  double sim_time = 0;         // s simulated
  double wall_time = 0;        // s of computation
  double solver_iterations = 0;  // mean solver iterations per step (of physics.solver_iterations)
  // The grasp's quality from the contacts between object and end effector when the hold began
  // (grasp_quality.h): Ferrari-Canny epsilon, the wrench hull's volume, and the contacts.
  double epsilon = 0, wrench_volume = 0;
  int start_contacts = 0;
  DisturbanceRecord disturbance;  // with JudgeSettings::disturbance, after a hold that held
};

// Judges the hold phase. Call start() once the lift is done, then observe() after every step
// until done().
class HoldJudge {
 public:
  HoldJudge(const JudgeSettings& settings, double table_height, std::string object,
            std::string effector);

  // Begins the hold: `tcp` is the end effector's grasp frame in the world now.
  void start(const sim::World& world, const sim::Body& object, const Pose& tcp);
  void observe(const sim::World& world, const sim::Body& object, const Pose& tcp,
               double commanded_force);
  bool done() const { return done_; }
  // Lowest point of the object above the table top (m).
  double lowestAboveTable(const sim::Body& object) const;
  const JudgeSettings& settings() const { return settings_; }
  double tableHeight() const { return table_height_; }  // m
  HoldRecord record() const { return record_; }

 private:
  void fail(const sim::World& world, const std::string& what);

  JudgeSettings settings_;
  double table_height_;
  std::string object_, effector_;
  Pose start_relative_ = Pose::Identity();  // object in the tcp frame at start
  double start_time_ = 0, last_contact_ = 0;
  double slip_onset_ = -1;  // s: when the slip first passed the tolerance
  long samples_ = 0;
  double contacts_sum_ = 0, force_sum_ = 0, commanded_sum_ = 0;
  bool done_ = false;
  HoldRecord record_;
};

// Runs the hold phase after a lift: an object already below the judge's margin slid out of the
// grasp while lifting ("slipped"); otherwise starts `judge` and steps `world` until it is done,
// giving it the end effector's grasp frame and the commanded grip force after every step.
HoldRecord watchHold(HoldJudge& judge, sim::World& world, const sim::Body& object,
                     const std::function<Pose()>& tcp,
                     const std::function<double()>& commanded_force);

// The record of a trial that a physics blow-up ended.
HoldRecord simulationErrorRecord(const sim::SimulationError& error);

// Runs `hold` on `world`: a physics blow-up becomes its "sim error" record, and the record is
// stamped (stampRecord) with the wall time since `wall_start`.
HoldRecord recordHold(sim::World& world, std::chrono::steady_clock::time_point wall_start,
                      const std::function<HoldRecord()>& hold);

// Stamps a finished trial's record with its simulated time, solver iterations and wall time.
void stampRecord(HoldRecord& record, const sim::World& world,
                 std::chrono::steady_clock::time_point wall_start);

}  // namespace orangesim::trial
