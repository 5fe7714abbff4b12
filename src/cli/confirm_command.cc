// cli: `orangesim dataset confirm` — a generated set's grasps executed again, each a little
// moved and turned, and kept only where they hold again (dataset/confirm.h says why).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/units.h"
#include "dataset/confirm.h"

namespace orangesim::cli {
namespace {

struct ConfirmArgs {
  dataset::ConfirmOptions o;
  double turn_deg = 3;
  std::string root = defaultProjectRoot();
  bool no_progress = false;
};

void runConfirm(ConfirmArgs& a) {
  a.o.turn = degreesToRadians(a.turn_deg);
  a.o.progress = !a.no_progress;
  const dataset::ConfirmSummary s = dataset::confirmDataset(a.o, a.root);
  const int made = s.images - s.resumed;
  std::cout << fmt::format(
      "{}: {} images ({} confirmed now, {} before) in {:.1f} s\n"
      "  {} of {} grasp lines kept ({:.1f} %) after {} executions; images with a grasp: {} "
      "before, {} after ({:.1f} % without)\n",
      a.o.out, s.images, made, s.resumed, s.seconds, s.kept, s.lines,
      100.0 * s.kept / std::max(1L, s.lines), s.trials, s.images_with_grasps_before,
      s.images_with_grasps_after,
      100.0 * (s.images - s.images_with_grasps_after) / std::max(1, s.images));
}

}  // namespace

void addConfirmCommand(CLI::App* dataset) {
  auto args = std::make_shared<ConfirmArgs>();
  dataset::ConfirmOptions& o = args->o;
  CLI::App* c = dataset->add_subcommand(
      "confirm",
      "Execute a generated set's grasps again, each moved and turned a little, and write the set "
      "with those that held every time (the other files linked)");
  c->add_option("--dataset", o.dataset, "the set made by `orangesim dataset generate`")
      ->required()
      ->check(CLI::ExistingDirectory);
  c->add_option("--out", o.out, "the confirmed set's folder")->required();
  c->add_option("--jitter", o.jitter,
                "m each grasp is moved across the image (at its depth), in a random direction")
      ->check(CLI::Range(0.0, 0.05))
      ->capture_default_str();
  c->add_option("--turn", args->turn_deg, "degrees each grasp is turned, either way")
      ->check(CLI::Range(0.0, 45.0))
      ->capture_default_str();
  c->add_option("--repeats", o.repeats, "executions a grasp must all survive")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
  c->add_option("--seed", o.seed, "random seed of the moves")->capture_default_str();
  c->add_option("--jobs", o.jobs, "worker processes")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_flag("--resume", o.resume, "go on with a confirmation that was stopped");
  c->add_option("--root", args->root, "project folder holding robots/");
  c->add_flag("--no-progress", args->no_progress, "no progress bar");
  c->callback([args] { runConfirm(*args); });
}

}  // namespace orangesim::cli
