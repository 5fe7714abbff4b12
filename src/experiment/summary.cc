#include "experiment/summary.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "trial/robot_trial.h"

namespace orangesim::experiment {

using scene::Effector;

namespace {

struct Tally {
  int trials = 0, successes = 0;
  std::map<std::string, int> reasons;
  int executed = 0, on_object = 0;  // executed grasps whose head-camera record says what they saw
};

std::map<std::pair<Effector, std::string>, Tally> tally(const RobotRunSummary& s) {
  std::map<std::pair<Effector, std::string>, Tally> out;
  for (const scenario::TrialResult& t : s.results) {
    Tally& k = out[{t.arm, t.object}];
    ++k.trials;
    k.successes += t.success;
    ++k.reasons[t.reason];
    if (!t.executed_sees.empty()) {
      ++k.executed;
      k.on_object += t.executed_sees == "object";
    }
  }
  return out;
}

std::string paperCell(const scenario::RobotExperiment& e, Effector arm, std::size_t object) {
  const auto it = e.paper.find(arm);
  if (it == e.paper.end() || object >= it->second.size()) return "—";
  return fmt::format("{}/{}", it->second[object], e.paper_trials);
}

// The per-object table beside the paper's.
std::string objectTable(const scenario::RobotExperiment& e,
                        const std::map<std::pair<Effector, std::string>, Tally>& t) {
  std::string md = fmt::format("# {}: grasps held for {:.0f} s, per object and arm\n\n", e.name,
                               e.scenarios.begin()->second.judge.hold_time);
  md += "| object |";
  std::string rule = "| --- |";
  for (Effector arm : e.arms) {
    md += fmt::format(" {} ({} arm) | paper |", scene::toString(arm), scene::armName(arm));
    rule += " --- | --- |";
  }
  md += "\n" + rule + "\n";
  std::map<Effector, Tally> totals;
  std::map<Effector, int> paper_totals;
  for (std::size_t i = 0; i < e.objects.size(); ++i) {
    md += "| " + e.objects[i] + " |";
    for (Effector arm : e.arms) {
      const auto it = t.find({arm, e.objects[i]});
      const Tally k = it == t.end() ? Tally{} : it->second;
      totals[arm].trials += k.trials;
      totals[arm].successes += k.successes;
      if (e.paper.count(arm) && i < e.paper.at(arm).size()) paper_totals[arm] += e.paper.at(arm)[i];
      md += fmt::format(" {}/{} | {} |", k.successes, k.trials, paperCell(e, arm, i));
    }
    md += "\n";
  }
  md += "| **all** |";
  for (Effector arm : e.arms) {
    const std::string paper =
        e.paper.count(arm)
            ? fmt::format("{}/{}", paper_totals[arm], e.paper_trials * int(e.objects.size()))
            : "—";
    md += fmt::format(" **{}/{}** | {} |", totals[arm].successes, totals[arm].trials, paper);
  }
  return md;
}

using Tallies = std::map<std::pair<Effector, std::string>, Tally>;

std::string outcomeTable(const scenario::RobotExperiment& e, const Tallies& t) {
  std::string md = "\n\n## Outcomes\n\n| outcome |";
  for (Effector arm : e.arms) md += fmt::format(" {} |", scene::toString(arm));
  md += "\n| --- |";
  for (std::size_t i = 0; i < e.arms.size(); ++i) md += " --- |";
  md += "\n";
  for (const char* reason : trial::kTrialOutcomes) {
    md += fmt::format("| {} |", reason);
    for (Effector arm : e.arms) {
      int n = 0;
      for (const auto& [key, k] : t)
        if (key.first == arm && k.reasons.count(reason)) n += k.reasons.at(reason);
      md += fmt::format(" {} |", n);
    }
    md += "\n";
  }
  // The world's truth about the pictures: the head camera's ray through each executed grasp's
  // centre meets the object, or something else first (the table beside it, say).
  md += "| executed grasps centred on the object |";
  for (Effector arm : e.arms) {
    int executed = 0, on_object = 0;
    for (const auto& [key, k] : t)
      if (key.first == arm) executed += k.executed, on_object += k.on_object;
    md += fmt::format(" {}/{} |", on_object, executed);
  }
  md += "\n";
  return md;
}

// Mean time per trial in each phase.
std::string timeTable(const RobotRunSummary& s) {
  double settle = 0, render = 0, propose = 0, plan = 0, execute = 0, wall = 0, sim = 0;
  for (const scenario::TrialResult& r : s.results) {
    settle += r.settle_seconds;
    render += r.render_seconds;
    propose += r.propose_seconds;
    plan += r.plan_seconds;
    execute += r.execute_seconds;
    wall += r.wall_seconds;
    sim += r.sim_seconds;
  }
  const double n = std::max<std::size_t>(1, s.results.size());
  std::string md = "\n## Time per trial (mean, s)\n\n| phase | wall time |\n| --- | --- |\n";
  md += fmt::format("| build and settle | {:.3f} |\n| render the head camera | {:.3f} |\n",
                    settle / n, render / n);
  md += fmt::format("| propose grasps (network) | {:.3f} |\n| IK and planning | {:.3f} |\n",
                    propose / n, plan / n);
  md += fmt::format("| execute and hold (physics) | {:.3f} |\n| **trial** | **{:.3f}** |\n",
                    execute / n, wall / n);
  md += fmt::format("\nSimulated {:.1f} s per trial ({:.0f}x real time per process). ", sim / n,
                    sim / std::max(1e-9, wall));
  md += fmt::format("This run: {} trials in {:.1f} s on {} process{}", s.results.size() - s.resumed,
                    s.wall_seconds, s.jobs, s.jobs > 1 ? "es" : "");
  md += s.resumed > 0 ? fmt::format(" ({} trials resumed from before).\n", s.resumed) : ".\n";
  return md;
}

}  // namespace

std::string summaryMarkdown(const scenario::RobotExperiment& e, const RobotRunSummary& s) {
  const auto t = tally(s);
  return objectTable(e, t) + outcomeTable(e, t) + timeTable(s);
}

std::string summaryCsv(const scenario::RobotExperiment& e, const RobotRunSummary& s) {
  const auto t = tally(s);
  std::string csv = "object,arm,effector,trials,successes,paper_successes,paper_trials";
  for (const char* reason : trial::kTrialOutcomes) csv += std::string(",") + reason;
  csv += "\n";
  for (Effector arm : e.arms)
    for (std::size_t i = 0; i < e.objects.size(); ++i) {
      const auto it = t.find({arm, e.objects[i]});
      const Tally k = it == t.end() ? Tally{} : it->second;
      const bool paper = e.paper.count(arm) && i < e.paper.at(arm).size();
      csv += fmt::format("{},{},{},{},{},{},{}", e.objects[i], scene::armName(arm),
                         scene::toString(arm), k.trials, k.successes,
                         paper ? std::to_string(e.paper.at(arm)[i]) : "",
                         paper ? std::to_string(e.paper_trials) : "");
      for (const char* reason : trial::kTrialOutcomes)
        csv += fmt::format(",{}", k.reasons.count(reason) ? k.reasons.at(reason) : 0);
      csv += "\n";
    }
  return csv;
}

}  // namespace orangesim::experiment
