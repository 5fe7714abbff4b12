// sweep (detail): every point's scenarios, read and checked before the first trial, and the
// variants their morphology and object scale make.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scene/morphology.h"
#include "scene/robot_model.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_run.h"
#include "trial/hold.h"
#include "trial/robot_trial.h"

namespace orangesim::sweep::internal {

// The scenarios of every point, read (and so checked) before any trial runs.
struct PreparedSweep {
  std::vector<std::pair<std::string, scene::Effector>> cases;  // (case, arm), the sweep's order
  std::vector<std::map<scene::Effector, trial::RobotTrialScenario>> robot;  // per point, kRobot
  std::vector<scene::Morphology> morphology;                                // per point, kRobot
  std::vector<std::string> objects;                                         // kRobot
  std::vector<std::vector<trial::HoldScenario>> holds;  // per point, one per case, kHold
};

// Reads every point's experiment or hold files with its overrides; throws Error naming the
// point.
PreparedSweep prepare(const Sweep& s, const std::string& root);
// Every trial of the sweep, point by point, in the sweep's order.
std::vector<SweepTrial> allTrials(const Sweep& s, const PreparedSweep& prepared);

// Writes the variants of every point's morphology and object scale under `dir` (one robot
// model per distinct morphology, the shipped one for the default) before any trial runs;
// returns each point's robot (none for a hold sweep).
std::vector<std::shared_ptr<const scene::RobotModel>> writeVariants(PreparedSweep& p,
                                                                    const std::string& root,
                                                                    const std::string& dir);

}  // namespace orangesim::sweep::internal
