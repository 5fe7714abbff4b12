// cli: `orangesim maps` — the map-reconstruction experiment (how well each ground-truth map
// representation reconstructs the annotated grasps).
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/table.h"
#include "grasp/reconstruction.h"

namespace orangesim::cli {
namespace {

struct MapsArgs {
  DatasetFlags dataset;
  std::string out;
  bool binary_q = false;
  bool max_jaw = false;
  bool no_progress = false;
  bool overwrite = false;
  bool compat_zero_angle = false;
  bool compat_blur_raw_angle = false;
  bool compat_exclude_border = false;
  bool compat_peak_ties = false;
  int pictures = 3;
  grasp::ReconstructionOptions options;
  MetricFlags metric;
};

void runMaps(MapsArgs& a) {
  const grasp::Dataset dataset = a.dataset.open();
  grasp::ReconstructionOptions& o = a.options;
  o.maps.soft_quality = !a.binary_q;
  o.maps.jaw = a.max_jaw ? grasp::JawChoice::kLargest : grasp::JawChoice::kSmallest;
  o.maps.compat_zero_angle_is_empty = a.compat_zero_angle;
  o.maps.compat_truncate_corners = a.metric.compat_truncate_corners;
  o.ggcnn.width_scale = o.maps.width_scale;
  o.ggcnn.compat_blur_raw_angle = a.compat_blur_raw_angle;
  o.ggcnn.compat_exclude_border = a.compat_exclude_border;
  o.ggcnn.compat_numpy_peak_ties = a.compat_peak_ties;
  o.match = a.metric.matchOptions();
  o.rule = a.metric.hitRule();
  o.progress = !a.no_progress;
  if (!a.out.empty()) {
    // Before any work: a used folder is refused (or emptied); the writers below make it.
    prepareOut(a.out, a.overwrite);
    o.pictures = a.pictures;
    o.picture_dir = (std::filesystem::path(a.out) / "pictures").string();
  }

  const grasp::ReconstructionResult r = grasp::reconstructDataset(dataset, o);
  if (r.images == 0)
    throw Error(fmt::format("{}: no image with an annotated grasp to reconstruct ({} without)",
                            a.dataset.folder, r.no_grasps));
  const std::string summary = fmt::format(
      "{} images ({} format, {} annotation lines), S = {}, N = {}: {:.1f} s, {:.0f} images/s",
      r.images, grasp::toString(dataset.format()), r.rectangles, o.maps.size, o.maps.bins,
      r.seconds, r.imagesPerSecond());
  std::cout << grasp::reconstructionReportTable(r).toText() << summary << "\n";
  if (r.no_grasps > 0) std::cout << r.no_grasps << " images without annotations left out\n";
  if (r.skipped_nan > 0)
    std::cout << r.skipped_nan << " Cornell rectangles with NaN corners skipped\n";
  if (!a.out.empty()) {
    const std::filesystem::path out(a.out);
    std::filesystem::create_directories(out);
    writeTextFile((out / "reconstruction.csv").string(), grasp::reconstructionCsvTable(r).toCsv());
    writeTextFile((out / "reconstruction.md").string(),
                  "# Map reconstruction\n\n" + grasp::reconstructionReportTable(r).toMarkdown() +
                      "\n" + summary + "\n");
    std::cout << "wrote " << (out / "reconstruction.md").string()
              << ", reconstruction.csv and pictures/\n";
  }
}

}  // namespace

void addMapsCommand(CLI::App& app) {
  auto args = std::make_shared<MapsArgs>();
  CLI::App* sub = app.add_subcommand(
      "maps", "How well ground-truth maps (GG-CNN and ORANGE) reconstruct a dataset's annotations");
  args->dataset.add(*sub);
  sub->add_option("--size", args->options.maps.size, "map size S in pixels")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  sub->add_option("--bins", args->options.maps.bins, "orientation bins N")
      ->check(CLI::Range(1, 180))
      ->capture_default_str();
  sub->add_option("--crop", args->options.crop,
                  "square crop in image pixels before resizing (0: whole image; default: 0 for "
                  "Jacquard, 300 around the grasps for Cornell)");
  sub->add_option("--width-scale", args->options.maps.width_scale,
                  "width normalisation in map pixels")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--binary-q", args->binary_q,
                "binary quality (1 inside the box) instead of soft Q");
  sub->add_flag("--max-jaw", args->max_jaw,
                "draw the largest jaw of a shared grasp, not the smallest");
  sub->add_option("--threads", args->options.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--limit", args->options.limit, "only the first N images (0: all)");
  sub->add_option("--out", args->out,
                  "write reconstruction.md, reconstruction.csv and pictures/ here");
  addOverwriteFlag(*sub, args->overwrite);
  sub->add_option("--pictures", args->pictures, "map pictures for the first N images (with --out)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_flag("--no-progress", args->no_progress, "no progress bar");
  sub->add_flag("--compat-zero-angle-empty", args->compat_zero_angle,
                "ORANGE code quirk: a stored angle of exactly 0 counts as empty");
  sub->add_flag("--compat-blur-raw-angle", args->compat_blur_raw_angle,
                "GG-CNN code quirk: blur the raw angle map, not cos and sin");
  sub->add_flag("--compat-exclude-border", args->compat_exclude_border,
                "GG-CNN code quirk: no peaks within 20 px of the border");
  sub->add_flag("--compat-peak-ties", args->compat_peak_ties,
                "GG-CNN code quirk: among equal maxima take the one numpy's argsort puts first "
                "(skimage's peak_local_max), not the first in row order");
  args->metric.add(*sub);
  sub->callback([args] { runMaps(*args); });
}

}  // namespace orangesim::cli
