// experiment: the robot experiment (experiments/ycb_per_arm.yaml): robot trials for each object
// and arm, shared out over worker processes, each trial's record appended to trials.jsonl as it
// ends (so a stopped run loses nothing and --resume skips what is done), and a summary beside the
// paper's table: summary.md and summary.csv.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiment/robot_trial.h"

namespace orangesim::experiment {

struct RobotExperiment {
  std::string name = "robot_experiment";
  std::vector<std::string> objects;  // folders of objects/
  std::vector<Arm> arms{Arm::kLeft, Arm::kRight};
  int trials = 5;  // per object and arm
  std::uint64_t seed = 1;
  // Each arm's trial settings (the right arm's physics steps at 1 kHz for the hand's light
  // phalanges); object_id is set per trial.
  std::map<Arm, RobotTrialScenario> scenarios;
  std::string model;  // model folder; "" for the shipped default
  // The paper's successes per arm and object (in `objects` order), of paper_trials each.
  std::map<Arm, std::vector<int>> paper;
  int paper_trials = 0;
};

struct RobotRunOptions {
  std::string out;  // results folder
  int trials = -1;  // per object and arm; < 0 keeps the experiment's
  std::optional<std::uint64_t> seed;
  bool resume = false;
  int jobs = 1;          // worker processes
  bool images = true;    // images/<trial>_grasps.png and _final.png
  bool progress = true;  // a line per trial on the log
};

// One finished trial as the summary needs it (read back from trials.jsonl).
struct TrialResult {
  std::string object;
  Arm arm = Arm::kLeft;
  int trial = 0;
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;
  double settle_seconds = 0, render_seconds = 0, propose_seconds = 0, plan_seconds = 0,
         execute_seconds = 0, wall_seconds = 0, sim_seconds = 0;
};

struct RobotRunSummary {
  std::vector<TrialResult> results;  // every trial in the folder, resumed ones included
  int resumed = 0;                   // trials found done
  double wall_seconds = 0;           // of this run
  int jobs = 1;
};

// The name of one trial: "<object>_<arm>_<trial>" (images and progress lines).
std::string trialName(const std::string& object, Arm arm, int trial);

// Runs the experiment into options.out. `make_proposer` is called once in each worker process
// (after the fork), so each loads its own model. Throws Error for a folder that holds trials of
// this experiment already without `resume`, one made with another seed, or a failing worker
// (after every finished trial is written).
RobotRunSummary runRobotExperiment(const RobotExperiment& experiment,
                                   const std::string& project_root, const RobotRunOptions& options,
                                   const std::function<BinGraspProposer()>& make_proposer);

// The per-object, per-arm table beside the paper's, failure reasons and time per phase.
std::string summaryMarkdown(const RobotExperiment& experiment, const RobotRunSummary& summary);
// object,arm,trials,successes,paper_successes,paper_trials, then a column per failure reason.
std::string summaryCsv(const RobotExperiment& experiment, const RobotRunSummary& summary);

}  // namespace orangesim::experiment
