// cli: `orangesim dataset ...` — making datasets (for now the analytic sample, `synth`).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "grasp/synthetic_dataset.h"

namespace orangesim::cli {
namespace {

struct SynthArgs {
  std::string out;
  bool no_progress = false;
  grasp::SynthOptions options;
};

void runSynth(const SynthArgs& a) {
  const auto s = grasp::writeSyntheticDataset(a.out, a.options, !a.no_progress);
  std::cout << fmt::format("wrote {} images, {} grasp lines ({:.1f} per image) to {} in {:.1f} s\n",
                           s.images, s.grasps, double(s.grasps) / s.images, a.out, s.seconds);
}

}  // namespace

void addDatasetCommand(CLI::App& app) {
  CLI::App* dataset = app.add_subcommand("dataset", "Make grasp datasets in Jacquard's layout");
  dataset->require_subcommand(1, 1);

  auto args = std::make_shared<SynthArgs>();
  CLI::App* synth = dataset->add_subcommand(
      "synth", "Analytic sample: boxes and cylinders seen from above, dense antipodal annotations");
  synth->add_option("--out", args->out, "output folder")->required();
  synth->add_option("--images", args->options.images, "number of images")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  synth->add_option("--seed", args->options.seed, "random seed")->capture_default_str();
  synth->add_option("--size", args->options.image_size, "image size in pixels (square)")
      ->check(CLI::Range(32, 8192))
      ->capture_default_str();
  synth->add_option("--max-objects", args->options.max_objects, "objects per image, 1 to N")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  synth->add_option("--views", args->options.views_per_object, "images per object folder")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  synth->add_flag("--stereo", args->options.stereo,
                  "also write _stereo_depth.tiff (depth + noise)");
  synth->add_flag("--no-progress", args->no_progress, "no progress bar");
  synth->callback([args] { runSynth(*args); });
}

}  // namespace orangesim::cli
