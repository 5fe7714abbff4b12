// scenario: a scenario file's `expect:` block, what its trials must show for a lab's CI to pass,
// read from the file and judged against the records the run wrote (one JSON object a trial).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config.h"

namespace orangesim::scenario {

// At least `min` held trials (or that share of them), among the trials of `arm` and `object`
// (empty: any). A trial record's arm is its `arm` (left, right) or `effector` (gripper, hand).
struct HeldRule {
  std::string arm, object;
  std::optional<int> min;
  std::optional<double> min_rate;
  std::string where;  // the rule's place in the file, for the verdict's message
};

// A recorded number, at a dotted path of each record ("hold.slip_m"), within [min, max] on
// every trial that records it; no trial recording it at all is a failure (a mistyped path).
struct FigureBound {
  std::string path;
  std::optional<double> min, max;
  std::string where;
};

struct Expectations {
  std::vector<HeldRule> held;
  std::vector<std::string> never;   // outcomes no trial may end with
  std::vector<std::string> always;  // every trial must end with one of these
  std::vector<FigureBound> figures;
  std::optional<double> max_wall_time;  // s, the whole run
  bool empty() const;
};

// expect: {held: [{arm, object, min | min_rate}...], never: [...], always: [...],
// figures: {PATH: {min, max}}, wall_time: {max: S}}. Outcomes must be trial outcomes
// (trial::kTrialOutcomes); unknown keys and values out of range are errors naming the key.
Expectations readExpectations(const Config& expect);

struct Verdict {
  std::vector<std::string> passed;  // each expectation met, said in words
  std::vector<std::string> failed;  // each one not met, with what the trials showed
  bool ok() const { return failed.empty(); }
};

// "## Expectations" and a line a rule, PASS or FAIL, for summary.md and the console.
std::string verdictMarkdown(const Verdict& v);

// Judges `records` (a run's trials.jsonl, or hold records) and the run's wall time.
Verdict judgeExpectations(const Expectations& e, const std::vector<nlohmann::json>& records,
                          double wall_time_s);

}  // namespace orangesim::scenario
