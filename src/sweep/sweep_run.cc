#include "sweep/sweep_run.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "core/folder_claim.h"
#include "core/jsonl.h"
#include "core/log.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "core/worker_pool.h"
#include "scenario/experiment_file.h"
#include "scenario/hold_file.h"
#include "scenario/records.h"
#include "scene/morphology.h"
#include "scene/robot_model.h"
#include "sim/urdf_loader.h"
#include "sweep/detail_prepared.h"
#include "trial/hold.h"
#include "trial/robot_trial.h"
#include "trial/variants.h"

namespace orangesim::sweep {

namespace fs = std::filesystem;
using json = nlohmann::json;
using scene::Effector;

Shard parseShard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.index >> slash >> s.count) || slash != '/' || !in.eof() || s.count < 1 ||
      s.index < 1 || s.index > s.count)
    throw Error("--shard '" + text + "': expected K/N with 1 <= K <= N (e.g. 2/4)");
  return s;
}

std::string trialKey(const SweepTrial& t) {
  return fmt::format("p{}/{}/{}/{}", t.point, t.case_id, scene::armName(t.arm), t.trial);
}

std::string trialKey(const json& r) {
  return fmt::format("p{}/{}/{}/{}", r.at("point").get<int>(), r.at("case").get<std::string>(),
                     r.at("arm").get<std::string>(), r.at("trial").get<int>());
}

namespace {

using internal::PreparedSweep;

std::string sweepDigest(const Sweep& s) {
  std::string text =
      fmt::format("{}|{}|{}|{}|{}|", int(s.kind), s.seed, s.trials, s.common_seeds, s.hold_jitter);
  for (const SweepPoint& p : s.points)
    for (const ConfigOverride& o : p.overrides) text += o.key + "=" + o.value + ";";
  if (s.kind == SweepKind::kRobot) text += readTextFile(s.experiment);
  for (const std::string& h : s.holds) text += readTextFile(h);
  return digestHex(text);
}

// The value of a point's setting as JSON: a number, true/false or text as YAML reads it.
json valueJson(const std::string& yaml) {
  try {
    return json::parse(yaml);
  } catch (const json::exception&) {
    return yaml;
  }
}

json pointValues(const SweepPoint& p) {
  json values = json::object();
  for (const auto& [key, value] : p.values) values[key] = valueJson(value);
  return values;
}

}  // namespace

json sweepManifest(const Sweep& s, const std::vector<SweepTrial>& all, Shard shard) {
  json points = json::array();
  for (const SweepPoint& p : s.points)
    points.push_back({{"index", p.index}, {"values", pointValues(p)}});
  json axes = json::array();
  for (const SweepAxis& a : s.axes) axes.push_back(a.key);
  json cases = json::array();
  for (const SweepTrial& t : all)
    if (t.point == 0 && t.trial == 0) cases.push_back({t.case_id, scene::armName(t.arm)});
  return {{"name", s.name},
          {"kind", s.kind == SweepKind::kRobot ? "robot" : "hold"},
          {"file", s.path},
          {"digest", sweepDigest(s)},
          {"seed", s.seed},
          {"seeds", s.common_seeds ? "common" : "per_point"},
          {"trials", s.trials},
          {"axes", axes},
          {"points", points},
          {"cases", cases},
          {"shard", {shard.index, shard.count}}};
}

std::vector<SweepTrial> manifestTrials(const json& m) {
  std::vector<SweepTrial> out;
  const int trials = m.at("trials").get<int>();
  for (const json& p : m.at("points"))
    for (const json& c : m.at("cases"))
      for (int k = 0; k < trials; ++k)
        out.push_back({p.at("index").get<int>(), c.at(0).get<std::string>(),
                       scene::parseArm(c.at(1).get<std::string>()), k});
  return out;
}

namespace {

// Moves a hold's grasp by up to `jitter` along world x, y and z, from the trial's own stream.
Pose jitteredGrasp(const Pose& grasp, double jitter, std::uint64_t seed, std::size_t case_index,
                   int trial) {
  if (jitter <= 0) return grasp;
  Rng rng = streamRng(seed, (std::uint64_t(case_index) << 24) | std::uint64_t(trial));
  Pose out = grasp;
  for (int a = 0; a < 3; ++a) out.translation()[a] += uniform(rng, -jitter, jitter);
  return out;
}

// Logs one line when the last trial of a point in this shard has ended.
class PointProgress {
 public:
  PointProgress(const Sweep& s, const std::vector<SweepTrial>& mine, int todo)
      : sweep_(s), todo_(todo), start_(std::chrono::steady_clock::now()) {
    for (const SweepTrial& t : mine) ++left_[t.point];
  }
  void done(const json& r, bool ran) {
    const int point = r.at("point").get<int>();
    auto& arm = tally_[point][r.at("arm").get<std::string>()];
    arm.first += r.at("success").get<bool>();
    ++arm.second;
    ran_ += ran;
    if (--left_[point] > 0 || !ran) return;
    std::string rates;
    for (const auto& [name, t] : tally_[point])
      rates += fmt::format("{}{} {}/{} held", rates.empty() ? "" : ", ", name, t.first, t.second);
    const double elapsed = secondsSince(start_);
    const double eta = ran_ > 0 ? elapsed / ran_ * (todo_ - ran_) : 0;
    log().info("sweep {}: point {}/{} ({}): {}; {}/{} trials run, ETA {:.0f} min", sweep_.name,
               point + 1, sweep_.points.size(), describe(sweep_.points[std::size_t(point)]), rates,
               ran_, todo_, eta / 60);
  }

 private:
  const Sweep& sweep_;
  int todo_, ran_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::map<int, int> left_;
  std::map<int, std::map<std::string, std::pair<int, int>>> tally_;
};

}  // namespace

namespace {

// The records already in a shard's folder (each must be one of the shard's trials, once).
std::vector<json> recordsBefore(const std::string& trials_path, const std::vector<SweepTrial>& mine,
                                bool resume, std::set<std::string>& done) {
  std::set<std::string> expected;
  for (const SweepTrial& t : mine) expected.insert(trialKey(t));
  std::vector<json> before = readJsonLines(trials_path);
  for (std::size_t i = 0; i < before.size(); ++i) {
    const std::string key = trialKey(before[i]);
    if (!expected.count(key) || !done.insert(key).second)
      throw Error(fmt::format("{}:{}: trial {} is not one of this shard's, or is there twice",
                              trials_path, i + 1, key));
  }
  if (!done.empty() && !resume)
    throw Error(
        fmt::format("{}: holds {} trials already; pass --resume to go on or choose "
                    "another folder",
                    trials_path, done.size()));
  return before;
}

// The trials not done, point by point (so that points finish in order), the hand's long trials
// first within each.
std::vector<int> runOrder(const std::vector<SweepTrial>& mine, const std::set<std::string>& done) {
  std::vector<int> todo;
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (!done.count(trialKey(mine[i]))) todo.push_back(int(i));
  std::stable_sort(todo.begin(), todo.end(), [&](int a, int b) {
    const SweepTrial &x = mine[std::size_t(a)], &y = mine[std::size_t(b)];
    if (x.point != y.point) return x.point < y.point;
    return (x.arm == Effector::kHand) > (y.arm == Effector::kHand);
  });
  return todo;
}

// Runs one trial of a sweep in a worker process: the robot's trial runner is made there (after
// the fork) on its first robot trial, and runs each point's trials on that point's robot.
class TrialWorker {
 public:
  TrialWorker(const Sweep& s, const PreparedSweep& prepared, const std::string& root,
              const experiment::ProposerFactory& make_proposer,
              std::vector<std::shared_ptr<const scene::RobotModel>> robots)
      : sweep_(s),
        prepared_(prepared),
        root_(root),
        make_proposer_(make_proposer),
        robots_(std::move(robots)) {
    for (std::size_t i = 0; i < prepared.cases.size(); ++i) case_index_[caseName(i)] = i;
  }
  void init() {
    if (!robots_.empty())
      runner_ = std::make_unique<trial::RobotTrials>(robots_.front(), root_, make_proposer_());
  }
  json run(const SweepTrial& t) {
    const std::uint64_t seed = pointSeed(sweep_, t.point);
    json line = {{"point", t.point},  {"values", pointValues(sweep_.points[std::size_t(t.point)])},
                 {"case", t.case_id}, {"arm", scene::armName(t.arm)},
                 {"trial", t.trial},  {"seed", seed}};
    if (sweep_.kind == SweepKind::kRobot) {
      trial::RobotTrialScenario sc = prepared_.robot[std::size_t(t.point)].at(t.arm);
      sc.object_id = t.case_id;
      runner_->useRobot(robots_[std::size_t(t.point)]);
      const trial::RobotTrialRecord r = runner_->run(sc, seed, t.trial);
      line["success"] = r.success;
      line["reason"] = r.reason;
      line["record"] = scenario::toJson(r);
      return line;
    }
    const std::size_t c = case_index_.at(t.case_id + "/" + scene::armName(t.arm));
    trial::HoldScenario sc = prepared_.holds[std::size_t(t.point)][c];
    const Pose grasp = jitteredGrasp(sc.grasp, sweep_.hold_jitter, seed, c, t.trial);
    const Eigen::Vector3d offset = grasp.translation() - sc.grasp.translation();
    sc.grasp = grasp;
    const trial::HoldRecord r = trial::runHold(sc, root_);
    line["success"] = r.held;
    line["reason"] = r.reason;
    line["record"] = scenario::toJson(r);
    line["record"]["grasp_offset_m"] = {offset.x(), offset.y(), offset.z()};
    return line;
  }

 private:
  std::string caseName(std::size_t i) const {
    return prepared_.cases[i].first + "/" + scene::armName(prepared_.cases[i].second);
  }
  const Sweep& sweep_;
  const PreparedSweep& prepared_;
  std::string root_;
  experiment::ProposerFactory make_proposer_;
  std::map<std::string, std::size_t> case_index_;
  std::vector<std::shared_ptr<const scene::RobotModel>> robots_;  // per point
  std::unique_ptr<trial::RobotTrials> runner_;
};

}  // namespace

SweepRunSummary runSweep(const Sweep& s, const std::string& root, const SweepRunOptions& o,
                         const experiment::ProposerFactory& make_proposer) {
  const auto start = std::chrono::steady_clock::now();
  if (o.out.empty()) throw Error("sweep: no results folder given");
  PreparedSweep prepared = internal::prepare(s, root);
  const std::vector<SweepTrial> all = internal::allTrials(s, prepared);
  std::vector<SweepTrial> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (int(i % std::size_t(o.shard.count)) == o.shard.index - 1) mine.push_back(all[i]);

  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error(o.out + ": cannot create the results folder: " + ec.message());
  // The folder's manifest must be this sweep's (its settings and base files) and this shard's.
  claimFolder(o.out + "/sweep.json", sweepManifest(s, all, o.shard), {"digest", "shard"}, "sweep");
  const std::string trials_path = o.out + "/trials.jsonl";
  std::set<std::string> done;
  const std::vector<json> before = recordsBefore(trials_path, mine, o.resume, done);
  const std::vector<int> todo = runOrder(mine, done);
  SweepRunSummary summary;
  summary.trials = int(mine.size());
  summary.resumed = int(done.size());
  const int jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  log().info(
      "sweep {}: {} points, {} trials in shard {}/{} ({} done before), {} to run in {} "
      "process{}, into {}",
      s.name, s.points.size(), mine.size(), o.shard.index, o.shard.count, done.size(), todo.size(),
      jobs, jobs > 1 ? "es" : "", o.out);

  std::ofstream out(trials_path, std::ios::app);
  if (!out) throw Error(trials_path + ": cannot write");
  TrialWorker worker(s, prepared, root, make_proposer,
                     internal::writeVariants(prepared, root, o.out + "/variants"));
  WorkerPool pool;
  pool.jobs = jobs;
  pool.init = [&] { worker.init(); };
  PointProgress progress(s, mine, int(todo.size()));
  for (const json& r : before) progress.done(r, false);
  runInWorkers(
      pool, todo, [&](int i) { return worker.run(mine[std::size_t(i)]).dump(); },
      [&](int, const std::string& line) {
        out << line << "\n" << std::flush;
        ++summary.ran;
        if (o.progress) progress.done(json::parse(line), true);
      });
  summary.wall_seconds = secondsSince(start);
  return summary;
}

}  // namespace orangesim::sweep
