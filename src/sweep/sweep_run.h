// sweep: running a sweep's trials (sweep_file.h) into a folder: every point's scenario read and
// checked before the first trial, the trials of one shard shared out over worker processes, each
// trial's record appended to trials.jsonl as it ends (--resume skips what is there), and one
// progress line per finished point with its success so far and the sweep's ETA.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/robot_experiment.h"
#include "scene/effector.h"
#include "sweep/sweep_file.h"

namespace orangesim::sweep {

// Shard K of N (1-based): the trials whose index in the sweep's order is K-1 modulo N.
struct Shard {
  int index = 1, count = 1;
};
// "K/N" with 1 <= K <= N; throws Error otherwise.
Shard parseShard(const std::string& text);

// One trial of a sweep: a point, a case (an object of the experiment, or a hold file's
// scenario), the arm and the trial number.
struct SweepTrial {
  int point = 0;
  std::string case_id;
  scene::Effector arm = scene::Effector::kGripper;
  int trial = 0;
};
// "p<point>/<case>/<arm>/<trial>": a trial's identity in the records.
std::string trialKey(const SweepTrial& t);
std::string trialKey(const nlohmann::json& record);

// The sweep's identity and plan as written to OUT/sweep.json: name, kind, digest (of the sweep
// file's settings and the base scenario files' contents), the points and their values, the
// cases, trials per point, the shard.
nlohmann::json sweepManifest(const Sweep& sweep, const std::vector<SweepTrial>& all, Shard shard);
// Every trial a manifest names, in the sweep's order (point, case, trial).
std::vector<SweepTrial> manifestTrials(const nlohmann::json& manifest);

struct SweepRunOptions {
  std::string out;  // results folder
  int jobs = 1;
  Shard shard;
  bool resume = false;
  bool progress = true;
};

struct SweepRunSummary {
  int trials = 0;   // of this shard
  int resumed = 0;  // found done
  int ran = 0;
  double wall_seconds = 0;
};

// Runs `sweep` into options.out. For a robot sweep `make_proposer` makes each worker's grasp
// proposer (the base experiment's model). Throws Error for a point whose scenario does not read
// (before any trial runs), a folder holding another sweep or shard, trials there without
// `resume`, or a failing worker (after every finished trial is written).
SweepRunSummary runSweep(const Sweep& sweep, const std::string& project_root,
                         const SweepRunOptions& options,
                         const experiment::ProposerFactory& make_proposer);

}  // namespace orangesim::sweep
