// sweep: a sweep's results folder read back: shards merged into one folder (every trial there
// exactly once), and the report — success rate per point and arm (and per object) with Wilson 95 %
// intervals, and the outcome mix — as Markdown and CSV, which scripts/plot_sweep.py draws.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace orangesim::sweep {

// The manifest (sweep.json) and the records (trials.jsonl) of a results folder.
struct SweepResults {
  nlohmann::json manifest;
  std::vector<nlohmann::json> records;
};
// Throws Error for a folder without a manifest or with a bad record.
SweepResults readSweepResults(const std::string& folder);

// Joins the shards in `folders` into `out` (sweep.json as one shard, trials.jsonl in the sweep's
// order). Throws Error, writing nothing, when the folders hold different sweeps, a trial is
// missing or there twice (naming it and the folders), or `out` is one of them.
void mergeSweeps(const std::vector<std::string>& folders, const std::string& out);

// Wilson's score interval for `successes` of `n` at 95 % (z = 1.96): {low, high}; {0, 1} for n = 0.
std::pair<double, double> wilsonInterval(int successes, int n);

// report.md, report.csv (point, each axis's value, arm, object or "all", trials, held, rate and
// its interval, the mean epsilon of the judged holds and the mean pull resisted by the disturbed
// ones, empty where there are none) and outcomes.csv (point, values, arm, reason, count) into
// `folder`. A folder with trials missing is reported with what it has, and the report says how many
// are missing. Returns the Markdown.
std::string writeSweepReport(const std::string& folder);

}  // namespace orangesim::sweep
