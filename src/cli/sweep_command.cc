// cli: `orangesim sweep SWEEP.yaml` — a sensitivity sweep (sweep/): the robot experiment or
// free-effector holds rerun at every point of a grid of settings, one JSON line per trial into
// OUT/trials.jsonl; `sweep merge DIR...` joins shards, `sweep report DIR` writes the tables and,
// through scripts/plot_sweep.py (matplotlib), the plots.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/log.h"
#include "proposers/orange_proposer.h"
#include "scenario/experiment_file.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_report.h"
#include "sweep/sweep_run.h"

namespace orangesim::cli {
namespace {

struct SweepArgs {
  std::string file, out, shard = "1/1", model;
  std::string root = defaultProjectRoot();
  int jobs = 1;
  bool resume = false;
};

void runSweepCommand(const SweepArgs& a) {
  const sweep::Sweep s = sweep::loadSweep(a.file);
  sweep::SweepRunOptions o;
  o.shard = sweep::parseShard(a.shard);
  o.jobs = a.jobs;
  o.resume = a.resume;
  o.out = a.out;
  if (o.out.empty()) {
    o.out = a.root + "/results/sweeps/" + s.name;
    if (o.shard.count > 1) o.out += fmt::format("/shard-{}-of-{}", o.shard.index, o.shard.count);
  }
  experiment::ProposerFactory factory;
  if (s.kind == sweep::SweepKind::kRobot) {
    const scenario::RobotExperiment e = scenario::loadRobotExperiment(s.experiment, a.root);
    const std::string model = modelFolderOrDefault(a.model.empty() ? e.model : a.model);
    log().info("sweep {}: model {}", s.name, model);
    factory = [model, peaks = e.proposals] { return proposers::loadPerBinProposer(model, peaks); };
  }
  const sweep::SweepRunSummary r = sweep::runSweep(s, a.root, o, factory);
  log().info("sweep {}: {} trials of shard {}/{} in {} ({} run now in {:.0f} s)", s.name, r.trials,
             o.shard.index, o.shard.count, o.out, r.ran, r.wall_seconds);
  if (o.shard.count == 1) std::cout << sweep::writeSweepReport(o.out);
}

// scripts/plot_sweep.py FOLDER: the plots of a reported folder (PNG and SVG, matplotlib).
void plotSweep(const std::string& root, const std::string& folder) {
  // Debian's own Python, which has python3-matplotlib, ahead of any other python3 on the PATH.
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command =
      fmt::format("{} '{}/scripts/plot_sweep.py' '{}'", python, root, folder);
  if (std::system(command.c_str()) != 0)
    throw Error("sweep report: " + command +
                " failed (python3-matplotlib is installed by scripts/setup.sh); the tables are "
                "written, --no-plots skips the plots");
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sub = app.add_subcommand(
      "sweep",
      "Sensitivity sweep: the robot experiment or holds rerun over a grid of settings "
      "(experiments/sweeps/*.yaml) into OUT/trials.jsonl; `sweep merge`, `sweep report`");
  sub->add_option("sweep", args->file, "sweep file (experiments/sweeps/*.yaml)")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", args->out,
                  "results folder (default results/sweeps/NAME, a shard's in shard-K-of-N/)");
  sub->add_option("--jobs", args->jobs, "worker processes")->check(CLI::Range(1, 256));
  sub->add_option("--shard", args->shard,
                  "K/N: run only the trials of shard K of N (their index modulo N is K-1)")
      ->capture_default_str();
  sub->add_flag("--resume", args->resume, "go on with the trials of a stopped sweep");
  sub->add_option("--model", args->model, "model folder (default: the experiment's)");
  sub->add_option("--root", args->root, "project folder holding robots/ and objects/")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();

  auto folders = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  CLI::App* merge =
      sub->add_subcommand("merge", "Join a sweep's shard folders into one (every trial once)");
  merge->add_option("folders", *folders, "the shards' results folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", *merged, "the merged folder")->required();
  merge->callback([folders, merged] {
    sweep::mergeSweeps(*folders, *merged);
    log().info("sweep merge: {} folders into {}", folders->size(), *merged);
    std::cout << sweep::writeSweepReport(*merged);
  });

  auto report_folder = std::make_shared<std::string>();
  auto no_plots = std::make_shared<bool>(false);
  CLI::App* report = sub->add_subcommand(
      "report",
      "Tables (report.md, report.csv, outcomes.csv) and plots (plots/) of a sweep folder");
  report->add_option("folder", *report_folder, "a sweep's results folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  report->add_flag("--no-plots", *no_plots, "write the tables only");
  report->callback([report_folder, no_plots, args] {
    std::cout << sweep::writeSweepReport(*report_folder);
    if (!*no_plots) plotSweep(args->root, *report_folder);
  });

  sub->callback([sub, args] {
    if (!sub->get_subcommands().empty()) return;
    if (args->file.empty()) throw Error("sweep: give a sweep file, or merge or report");
    runSweepCommand(*args);
  });
}

}  // namespace orangesim::cli
