// experiment: running the robot experiment (scenario/experiment_file.h) into a results folder:
// robot trials for each object and arm, shared out over worker processes, each trial's record
// appended to trials.jsonl as it ends (so a stopped run loses nothing and --resume skips what
// is done), and the pictures of each trial. summary.h makes the tables from the folder.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/experiment_file.h"
#include "scenario/records.h"
#include "trial/perception.h"

namespace orangesim::experiment {

struct RobotRunOptions {
  std::string out;  // results folder
  int trials = -1;  // per object and arm; < 0 keeps the experiment's
  std::optional<std::uint64_t> seed;
  bool resume = false;
  int jobs = 1;          // worker processes
  bool images = true;    // images/<trial>_grasps.png and _final.png
  bool progress = true;  // a line per trial on the log
  bool trace = false;    // each trial's execution phase by phase on the log (RobotTrialScenario)
  // What made the folder, written to OUT/run.json by the first run and checked by every later
  // one: a run into a folder of another experiment, settings, model or seed is refused. Its
  // keys "experiment", "digest", "model_digest" and "seed" are compared (runManifest makes
  // them; the seed is the run's). Null: no manifest (library callers that own their folder).
  nlohmann::json manifest;
};

// The manifest of a run of the experiment file at `path` with `overrides` (its name, a digest of
// the file's text and the overrides), the model folder and a digest of its card and weights, and
// the seed.
nlohmann::json runManifest(const std::string& path, const std::vector<ConfigOverride>& overrides,
                           const std::string& model_folder, std::uint64_t seed);

struct RobotRunSummary {
  std::vector<scenario::TrialResult> results;  // every trial in the folder, resumed ones included
  int resumed = 0;                             // trials found done
  double wall_seconds = 0;                     // of this run
  int jobs = 1;
};

// The name of one trial: "<object>_<arm>_<trial>" (images and progress lines).
std::string trialName(const std::string& object, scene::Effector arm, int trial);

// Makes a worker's proposer; called once in each worker process (after the fork), so that each
// loads its own model.
using ProposerFactory = std::function<std::unique_ptr<trial::GraspProposer>()>;

// Runs the experiment into options.out. Throws Error for a folder that holds trials of this
// experiment already without `resume`, one made with another seed, or a failing worker (after
// every finished trial is written).
RobotRunSummary runRobotExperiment(const scenario::RobotExperiment& experiment,
                                   const std::string& project_root, const RobotRunOptions& options,
                                   const ProposerFactory& make_proposer);

}  // namespace orangesim::experiment
