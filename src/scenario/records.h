// scenario: trial records as JSON, the results' file format: a hold's judge record (what
// `orangesim hold` prints), a robot trial's line of trials.jsonl, and the part of that line a
// summary reads back.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/effector.h"
#include "trial/judge.h"
#include "trial/robot_trial.h"

namespace orangesim::scenario {

nlohmann::json toJson(const trial::HoldRecord& r);

// One robot trial's record as a trials.jsonl line.
nlohmann::json toJson(const trial::RobotTrialRecord& r);

// One finished trial as the summary needs it (read back from trials.jsonl).
struct TrialResult {
  std::string object;
  scene::Effector arm = scene::Effector::kGripper;
  int trial = 0;
  std::uint64_t seed = 0;
  bool success = false;
  std::string reason;
  // What the head camera's ray through the executed grasp's centre met first ("object",
  // "table", ...): "" when no grasp was executed, or for records written before it was kept.
  std::string executed_sees;
  double settle_seconds = 0, render_seconds = 0, propose_seconds = 0, plan_seconds = 0,
         execute_seconds = 0, wall_seconds = 0, sim_seconds = 0;
};
// Throws nlohmann::json::exception or Error for a line that is not a trial record.
TrialResult trialResultFromJson(const nlohmann::json& j);

}  // namespace orangesim::scenario
