#include "experiment/robot_experiment.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/clock.h"
#include "core/error.h"
#include "core/folder_claim.h"
#include "core/jsonl.h"
#include "core/log.h"
#include "core/text_file.h"
#include "core/worker_pool.h"
#include "grasp/image_io.h"
#include "scene/robot_model.h"
#include "trial/robot_trial.h"
#include "trial/variants.h"

namespace orangesim::experiment {

namespace fs = std::filesystem;
using json = nlohmann::json;
using scenario::TrialResult;
using scene::Effector;

namespace {

struct TrialSlot {
  std::string object;
  Effector arm;
  int trial;
};

// The finished trials of a results folder (a last line cut short by a stop is dropped).
std::vector<TrialResult> readTrials(const std::string& path) {
  std::vector<TrialResult> out;
  const std::vector<json> lines = readJsonLines(path);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      out.push_back(scenario::trialResultFromJson(lines[i]));
    } catch (const std::exception& e) {
      throw Error(fmt::format("{}:{}: not a trial record ({})", path, i + 1, e.what()));
    }
  }
  return out;
}

// The trials done already in the folder (same seed, and only with `resume`), by name.
std::set<std::string> trialsDone(const std::string& trials_path, std::uint64_t seed, bool resume,
                                 RobotRunSummary& summary) {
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
  if (summary.resumed > 0 && !resume)
    throw Error(
        fmt::format("{}: holds {} trials already; pass --resume to go on or choose another folder",
                    trials_path, summary.resumed));
  return done;
}

// The folder must be this run's (OUT/run.json); a folder of trials without one was made by an
// older orangesim and is not known to match.
void claimRunFolder(const RobotRunOptions& o, std::uint64_t seed, const std::string& trials_path) {
  if (o.manifest.is_null()) return;
  json manifest = o.manifest;
  manifest["seed"] = seed;
  if (!fs::exists(o.out + "/run.json") && fs::exists(trials_path) && fs::file_size(trials_path))
    throw Error(o.out +
                ": holds trials but no run.json saying what made them; choose another "
                "folder");
  claimFolder(o.out + "/run.json", manifest, {"experiment", "digest", "model_digest", "seed"},
              "run");
}

void writeImages(const std::string& stem, const trial::TrialImages& images) {
  if (!images.grasps.empty()) grasp::writeImage(stem + "_grasps.png", images.grasps);
  if (!images.head_depth.empty()) grasp::writeDepthTiff(stem + "_depth.tiff", images.head_depth);
  if (!images.final_frame.empty()) grasp::writeImage(stem + "_final.png", images.final_frame);
  for (const auto& [phase, picture] : images.phases)
    grasp::writeImage(stem + "_" + phase + ".png", picture);
}

}  // namespace

json runManifest(const std::string& path, const std::vector<ConfigOverride>& overrides,
                 const std::string& model_folder, std::uint64_t seed) {
  std::string settings = readTextFile(path, "experiment file");
  for (const ConfigOverride& o : overrides) settings += "\n--set " + o.key + "=" + o.value;
  std::string model;
  for (const char* file : {"card.json", "model.pt"})
    model += readTextFile((fs::path(model_folder) / file).string(), "model file");
  return {{"experiment", fs::path(path).stem().string()},
          {"file", path},
          {"digest", digestHex(settings)},
          {"model", fs::path(model_folder).lexically_normal().string()},
          {"model_digest", digestHex(model)},
          {"seed", seed}};
}

std::string trialName(const std::string& object, Effector arm, int trial) {
  return fmt::format("{}_{}_{}", object, scene::armName(arm), trial);
}

namespace {

// Every trial of the experiment into `slots`; returns the indices of those not `done`, in the
// order to run them. The workers take the next trial as they come free, so the longest go first:
// the hand's (1 kHz, 7-9 s of a core where the gripper's take 2-3 s), and the gripper's fill in
// at the end.
std::vector<int> trialsToRun(const scenario::RobotExperiment& e, int trials,
                             const std::set<std::string>& done, std::vector<TrialSlot>& slots) {
  std::vector<int> todo;
  for (Effector arm : e.arms)
    for (const std::string& object : e.objects)
      for (int k = 0; k < trials; ++k) {
        if (!done.count(trialName(object, arm, k))) todo.push_back(int(slots.size()));
        slots.push_back({object, arm, k});
      }
  std::stable_partition(todo.begin(), todo.end(),
                        [&](int i) { return slots[std::size_t(i)].arm == Effector::kHand; });
  return todo;
}

}  // namespace

RobotRunSummary runRobotExperiment(const scenario::RobotExperiment& e, const std::string& root,
                                   const RobotRunOptions& o, const ProposerFactory& make_proposer) {
  const auto start = std::chrono::steady_clock::now();
  if (o.out.empty()) throw Error("run: no results folder given");
  std::error_code ec;
  fs::create_directories(o.out + (o.images ? "/images" : ""), ec);
  if (ec) throw Error(o.out + ": cannot create the results folder: " + ec.message());
  const std::uint64_t seed = o.seed ? *o.seed : e.seed;
  const int trials = o.trials > 0 ? o.trials : e.trials;
  const std::string trials_path = o.out + "/trials.jsonl";
  claimRunFolder(o, seed, trials_path);
  RobotRunSummary summary;
  const std::set<std::string> done = trialsDone(trials_path, seed, o.resume, summary);

  std::vector<TrialSlot> slots;
  const std::vector<int> todo = trialsToRun(e, trials, done, slots);
  summary.jobs = std::max(1, std::min(o.jobs, int(todo.size())));
  log().info("run {}: {} trials to run into {} ({} done before), {} process{}", e.name, todo.size(),
             o.out, summary.resumed, summary.jobs, summary.jobs > 1 ? "es" : "");

  std::ofstream out(trials_path, std::ios::app);
  if (!out) throw Error(trials_path + ": cannot write");
  // The robot model (the shipped one, or the variant of the experiment's morphology, written
  // beside the results with the objects' scaled variants) is parsed once, here; every worker
  // inherits it. The proposer and the cameras are each worker's, made after the fork.
  const std::string variants = o.out + "/variants";
  const auto robot = trial::robotVariant(e.morphology, root, variants);
  std::map<Effector, trial::RobotTrialScenario> scenarios = e.scenarios;
  for (auto& [arm, sc] : scenarios) trial::useObjectVariants(sc, e.objects, root, variants);
  std::unique_ptr<trial::RobotTrials> runner;
  WorkerPool pool;
  pool.jobs = summary.jobs;
  pool.init = [&] {
    runner = std::make_unique<trial::RobotTrials>(robot, root, make_proposer(), o.images);
  };
  auto work = [&](int index) {
    const TrialSlot& s = slots[std::size_t(index)];
    trial::RobotTrialScenario sc = scenarios.at(s.arm);
    sc.object_id = s.object;
    sc.trace = o.trace;
    trial::TrialImages images;
    const trial::RobotTrialRecord r = runner->run(sc, seed, s.trial, o.images ? &images : nullptr);
    if (o.images) writeImages(o.out + "/images/" + trialName(s.object, s.arm, s.trial), images);
    return scenario::toJson(r).dump();
  };
  int finished = summary.resumed;
  const int total = int(slots.size());
  runInWorkers(pool, todo, work, [&](int, const std::string& line) {
    out << line << "\n" << std::flush;
    const TrialResult t = scenario::trialResultFromJson(json::parse(line));
    summary.results.push_back(t);
    ++finished;
    if (o.progress)
      log().info("trial {}/{} {}: {} ({:.1f} s simulated in {:.1f} s)", finished, total,
                 trialName(t.object, t.arm, t.trial), t.success ? "held" : t.reason, t.sim_seconds,
                 t.wall_seconds);
  });
  summary.wall_seconds = secondsSince(start);
  return summary;
}

}  // namespace orangesim::experiment
