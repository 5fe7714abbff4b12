#include "experiment/robot_experiment.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/log.h"
#include "core/worker_pool.h"
#include "experiment/scenario_io.h"
#include "grasp/image_io.h"

namespace orangesim::experiment {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

struct TrialSlot {
  std::string object;
  Arm arm;
  int trial;
};

// The finished trials of a results folder; a last line cut short by a stop is dropped (the file
// is rewritten without it), any other bad line is an error.
std::vector<TrialResult> readTrials(const std::string& path) {
  std::vector<TrialResult> out;
  std::ifstream in(path);
  if (!in) return out;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  in.close();
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      out.push_back(trialResultFromJson(json::parse(lines[i])));
      kept.push_back(lines[i]);
    } catch (const std::exception& e) {
      if (i + 1 < lines.size())
        throw Error(fmt::format("{}:{}: not a trial record ({})", path, i + 1, e.what()));
      log().warn("{}: dropping its last line, cut short ({})", path, e.what());
      std::ofstream rewrite(path, std::ios::trunc);
      for (const std::string& k : kept) rewrite << k << "\n";
    }
  }
  return out;
}

}  // namespace

std::string trialName(const std::string& object, Arm arm, int trial) {
  return fmt::format("{}_{}_{}", object, toString(arm), trial);
}

RobotRunSummary runRobotExperiment(const RobotExperiment& e, const std::string& root,
                                   const RobotRunOptions& o,
                                   const std::function<BinGraspProposer()>& make_proposer) {
  const auto start = std::chrono::steady_clock::now();
  if (o.out.empty()) throw Error("run: no results folder given");
  std::error_code ec;
  fs::create_directories(o.out + (o.images ? "/images" : ""), ec);
  if (ec) throw Error(o.out + ": cannot create the results folder: " + ec.message());
  const std::uint64_t seed = o.seed ? *o.seed : e.seed;
  const int trials = o.trials > 0 ? o.trials : e.trials;
  const std::string trials_path = o.out + "/trials.jsonl";

  RobotRunSummary summary;
  summary.results = readTrials(trials_path);
  std::set<std::string> done;
  for (const TrialResult& t : summary.results) {
    if (t.seed != seed)
      throw Error(fmt::format(
          "{}: holds trials run with seed {}, not {}; choose another folder or the same seed",
          trials_path, t.seed, seed));
    done.insert(trialName(t.object, t.arm, t.trial));
  }
  summary.resumed = int(summary.results.size());
  if (summary.resumed > 0 && !o.resume)
    throw Error(
        fmt::format("{}: holds {} trials already; pass --resume to go on or choose another folder",
                    trials_path, summary.resumed));

  std::vector<TrialSlot> slots;
  std::vector<int> todo;
  for (Arm arm : e.arms)
    for (const std::string& object : e.objects)
      for (int k = 0; k < trials; ++k) {
        if (!done.count(trialName(object, arm, k))) todo.push_back(int(slots.size()));
        slots.push_back({object, arm, k});
      }
  summary.jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  log().info("run {}: {} trials to run into {} ({} done before), {} process{}", e.name, todo.size(),
             o.out, summary.resumed, summary.jobs, summary.jobs > 1 ? "es" : "");

  std::ofstream out(trials_path, std::ios::app);
  if (!out) throw Error(trials_path + ": cannot write");
  std::unique_ptr<RobotTrials> runner;  // one per worker process, made after the fork
  WorkerPool pool;
  pool.jobs = summary.jobs;
  pool.init = [&] { runner = std::make_unique<RobotTrials>(root, make_proposer()); };
  auto work = [&](int index) {
    const TrialSlot& s = slots[std::size_t(index)];
    RobotTrialScenario sc = e.scenarios.at(s.arm);
    sc.object_id = s.object;
    TrialImages images;
    const RobotTrialRecord r = runner->run(sc, seed, s.trial, o.images ? &images : nullptr);
    if (o.images) {
      const std::string stem = o.out + "/images/" + trialName(s.object, s.arm, s.trial);
      if (!images.grasps.empty()) grasp::writeImage(stem + "_grasps.png", images.grasps);
      if (!images.head_depth.empty())
        grasp::writeDepthTiff(stem + "_depth.tiff", images.head_depth);
      if (!images.final_frame.empty()) grasp::writeImage(stem + "_final.png", images.final_frame);
    }
    return toJson(r).dump();
  };
  int finished = summary.resumed;
  const int total = int(slots.size());
  runInWorkers(pool, todo, work, [&](int, const std::string& line) {
    out << line << "\n" << std::flush;
    const TrialResult t = trialResultFromJson(json::parse(line));
    summary.results.push_back(t);
    ++finished;
    if (o.progress)
      log().info("trial {}/{} {}: {} ({:.1f} s simulated in {:.1f} s)", finished, total,
                 trialName(t.object, t.arm, t.trial), t.success ? "held" : t.reason, t.sim_seconds,
                 t.wall_seconds);
  });
  summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

namespace {

const char* const kReasons[] = {"held",        "no_feasible_grasp", "plan_failed", "missed",
                                "knocked_off", "slipped",           "dropped",     "sim_error"};

struct Tally {
  int trials = 0, successes = 0;
  std::map<std::string, int> reasons;
};

std::map<std::pair<Arm, std::string>, Tally> tally(const RobotRunSummary& s) {
  std::map<std::pair<Arm, std::string>, Tally> out;
  for (const TrialResult& t : s.results) {
    Tally& k = out[{t.arm, t.object}];
    ++k.trials;
    k.successes += t.success;
    ++k.reasons[t.reason];
  }
  return out;
}

std::string paperCell(const RobotExperiment& e, Arm arm, std::size_t object) {
  const auto it = e.paper.find(arm);
  if (it == e.paper.end() || object >= it->second.size()) return "—";
  return fmt::format("{}/{}", it->second[object], e.paper_trials);
}

}  // namespace

std::string summaryMarkdown(const RobotExperiment& e, const RobotRunSummary& s) {
  const auto t = tally(s);
  std::string md = fmt::format("# {}: grasps held for {:.0f} s, per object and arm\n\n", e.name,
                               e.scenarios.begin()->second.judge.hold_time);
  md += "| object |";
  std::string rule = "| --- |";
  for (Arm arm : e.arms) {
    md += fmt::format(" {} ({} arm) | paper |", effectorOf(arm), toString(arm));
    rule += " --- | --- |";
  }
  md += "\n" + rule + "\n";
  std::map<Arm, Tally> totals;
  std::map<Arm, int> paper_totals;
  for (std::size_t i = 0; i < e.objects.size(); ++i) {
    md += "| " + e.objects[i] + " |";
    for (Arm arm : e.arms) {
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
  for (Arm arm : e.arms) {
    const std::string paper =
        e.paper.count(arm)
            ? fmt::format("{}/{}", paper_totals[arm], e.paper_trials * int(e.objects.size()))
            : "—";
    md += fmt::format(" **{}/{}** | {} |", totals[arm].successes, totals[arm].trials, paper);
  }
  md += "\n\n## Outcomes\n\n| outcome |";
  for (Arm arm : e.arms) md += fmt::format(" {} |", effectorOf(arm));
  md += "\n| --- |";
  for (std::size_t i = 0; i < e.arms.size(); ++i) md += " --- |";
  md += "\n";
  for (const char* reason : kReasons) {
    md += fmt::format("| {} |", reason);
    for (Arm arm : e.arms) {
      int n = 0;
      for (const auto& [key, k] : t)
        if (key.first == arm && k.reasons.count(reason)) n += k.reasons.at(reason);
      md += fmt::format(" {} |", n);
    }
    md += "\n";
  }
  // Mean time per trial in each phase.
  double settle = 0, render = 0, propose = 0, plan = 0, execute = 0, wall = 0, sim = 0;
  for (const TrialResult& r : s.results) {
    settle += r.settle_seconds;
    render += r.render_seconds;
    propose += r.propose_seconds;
    plan += r.plan_seconds;
    execute += r.execute_seconds;
    wall += r.wall_seconds;
    sim += r.sim_seconds;
  }
  const double n = std::max<std::size_t>(1, s.results.size());
  md += "\n## Time per trial (mean, s)\n\n| phase | wall time |\n| --- | --- |\n";
  md += fmt::format("| build and settle | {:.3f} |\n| render the head camera | {:.3f} |\n",
                    settle / n, render / n);
  md += fmt::format(
      "| propose grasps (network) | {:.3f} |\n| IK and planning, both arms | {:.3f} |\n",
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

std::string summaryCsv(const RobotExperiment& e, const RobotRunSummary& s) {
  const auto t = tally(s);
  std::string csv = "object,arm,effector,trials,successes,paper_successes,paper_trials";
  for (const char* reason : kReasons) csv += std::string(",") + reason;
  csv += "\n";
  for (Arm arm : e.arms)
    for (std::size_t i = 0; i < e.objects.size(); ++i) {
      const auto it = t.find({arm, e.objects[i]});
      const Tally k = it == t.end() ? Tally{} : it->second;
      const bool paper = e.paper.count(arm) && i < e.paper.at(arm).size();
      csv += fmt::format("{},{},{},{},{},{},{}", e.objects[i], toString(arm), effectorOf(arm),
                         k.trials, k.successes, paper ? std::to_string(e.paper.at(arm)[i]) : "",
                         paper ? std::to_string(e.paper_trials) : "");
      for (const char* reason : kReasons)
        csv += fmt::format(",{}", k.reasons.count(reason) ? k.reasons.at(reason) : 0);
      csv += "\n";
    }
  return csv;
}

}  // namespace orangesim::experiment
