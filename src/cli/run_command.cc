// cli: `orangesim run EXPERIMENT.yaml` — the robot experiment: head camera, the shipped ORANGE
// model's per-bin grasps, planning for each arm, execution and the 10 s hold, trial by trial into
// results/NAME/trials.jsonl, then summary.md and summary.csv beside the paper's table.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/jsonl.h"
#include "core/log.h"
#include "experiment/robot_experiment.h"
#include "experiment/summary.h"
#include "proposers/orange_proposer.h"
#include "scenario/experiment_file.h"

namespace orangesim::cli {
namespace {

struct RunArgs {
  std::string experiment, out, model;
  std::string root = defaultProjectRoot();
  int trials = -1, jobs = 1;
  long long seed = -1;
  bool resume = false, no_images = false, trace = false;
  OverrideFlags sets;
};

void runRunCommand(const RunArgs& a) {
  const scenario::RobotExperiment e =
      scenario::loadRobotExperiment(a.experiment, a.root, a.sets.overrides());
  const std::string model = modelFolderOrDefault(a.model.empty() ? e.model : a.model);
  experiment::RobotRunOptions o;
  o.out = a.out.empty() ? a.root + "/results/" + e.name : a.out;
  o.trials = a.trials;
  if (a.seed >= 0) o.seed = std::uint64_t(a.seed);
  o.resume = a.resume;
  o.jobs = a.jobs;
  o.images = !a.no_images;
  o.trace = a.trace;
  o.manifest = experiment::runManifest(a.experiment, a.sets.overrides(), model, e.seed);
  log().info("run {}: model {}", e.name, model);
  const experiment::RobotRunSummary s = experiment::runRobotExperiment(
      e, a.root, o, [&] { return proposers::loadPerBinProposer(model, e.proposals); });
  std::string md = experiment::summaryMarkdown(e, s);
  std::optional<scenario::Verdict> verdict;
  if (!e.expect.empty()) {
    // Judged on every trial in the folder (a resumed run's too), against this run's wall time.
    verdict = scenario::judgeExpectations(e.expect, readJsonLines(o.out + "/trials.jsonl"),
                                          s.wall_seconds);
    md += scenario::verdictMarkdown(*verdict);
  }
  writeFileAtomically(o.out + "/summary.md", md);
  writeFileAtomically(o.out + "/summary.csv", experiment::summaryCsv(e, s));
  std::cout << md;
  log().info("run {}: wrote {}/summary.md and summary.csv", e.name, o.out);
  if (verdict && !verdict->ok())
    throw ExpectationFailed(fmt::format("{}: {} of {} ({})", a.experiment, verdict->failed.size(),
                                        verdict->failed.size() + verdict->passed.size(),
                                        fmt::join(verdict->failed, "; ")));
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "The robot experiment: head camera -> ORANGE per-bin grasps -> planning per arm -> "
      "execution -> 10 s hold (trials.jsonl, summary.md, summary.csv)");
  sub->add_option("experiment", args->experiment, "experiment YAML (experiments/ycb_per_arm.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "results folder (default results/NAME)");
  sub->add_option("--trials", args->trials, "trials per object and arm (default: the file's)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--seed", args->seed, "random seed (default: the file's)")
      ->check(CLI::Range(0LL, 1LL << 62));
  sub->add_flag("--resume", args->resume, "go on with the trials of a stopped run");
  args->sets.add(*sub);
  sub->add_option("--jobs", args->jobs, "worker processes")->check(CLI::Range(1, 256));
  sub->add_option("--model", args->model, "model folder (default: the file's, else models/default)")
      ->check(CLI::ExistingDirectory);
  sub->add_flag("--no-images", args->no_images, "do not write the per-trial images");
  sub->add_flag("--trace", args->trace,
                "log each trial's execution by phase: the object in the tool frame, what touches "
                "it and how hard");
  sub->add_option("--root", args->root, "project folder holding robots/ and objects/")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  sub->callback([args] { runRunCommand(*args); });
}

}  // namespace orangesim::cli
