// experiment: the robot experiment's summary for people and for spreadsheets: the per-object,
// per-arm table beside the paper's, the outcomes, and the time per phase.
#pragma once

#include <string>

#include "experiment/robot_experiment.h"

namespace orangesim::experiment {

// summary.md: the table beside the paper's, failure reasons and time per phase.
std::string summaryMarkdown(const scenario::RobotExperiment& experiment,
                            const RobotRunSummary& summary);
// summary.csv: object,arm,effector,trials,successes,paper_successes,paper_trials, then a column
// per outcome.
std::string summaryCsv(const scenario::RobotExperiment& experiment, const RobotRunSummary& summary);

}  // namespace orangesim::experiment
