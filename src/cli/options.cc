#include "cli/options.h"

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "core/output_folder.h"

namespace orangesim::cli {

std::string defaultProjectRoot() {
  const char* env = std::getenv("ORANGESIM_ROOT");
  return env && *env ? env : ORANGESIM_SOURCE_DIR;
}

std::string modelFolderOrDefault(const std::string& given) {
  if (!given.empty()) return given;
  const std::string folder = defaultProjectRoot() + "/models/default";
  if (!std::filesystem::exists(folder + "/card.json")) {
    throw Error("no --model given and no shipped model at " + folder +
                " (give --model, or train it with scripts/train-default-model.sh)");
  }
  return folder;
}

void DatasetFlags::add(CLI::App& sub) {
  sub.add_option("--dataset", folder, "dataset folder (Jacquard or Cornell layout)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub.add_option("--format", format, "jacquard, cornell or auto (from the file names)")
      ->check(CLI::IsMember({"auto", "jacquard", "cornell"}))
      ->capture_default_str();
}

void DatasetFlags::addDepth(CLI::App& sub) {
  sub.add_option("--depth", depth,
                 "the images' depth: perfect, stereo (the sensor's, _stereo_depth.tiff), or model "
                 "(the one the model was trained on, input_depth in its card)")
      ->check(CLI::IsMember({"model", "perfect", "stereo"}))
      ->capture_default_str();
}

grasp::Dataset DatasetFlags::open(grasp::DepthSource model_depth) const {
  grasp::Dataset d = format == "auto"
                         ? grasp::Dataset::open(folder)
                         : grasp::Dataset::open(folder, grasp::parseDatasetFormat(format));
  useDepth(d, model_depth);
  return d;
}

void DatasetFlags::useDepth(grasp::Dataset& d, grasp::DepthSource model_depth) const {
  if (d.format() == grasp::DatasetFormat::kCornell && depth == "model") return;
  d.useDepth(depth == "model" ? model_depth : grasp::parseDepthSource(depth));
}

void MetricFlags::add(CLI::App& sub) {
  sub.add_option("--iou-method", iou_method,
                 "IoU of rotated rectangles: exact (polygon clipping) or "
                 "raster (pixel counting, as the reference code; in the map's pixels for maps "
                 "and a model's eval)")
      ->check(CLI::IsMember({"exact", "raster"}))
      ->capture_default_str();
  sub.add_option("--hit", hit,
                 "IoU above threshold: strict (>), inclusive (>=) or orange-floor "
                 "(floor(100 IoU) >= 100 t, ORANGE's code)")
      ->check(CLI::IsMember({"strict", "inclusive", "orange-floor"}))
      ->capture_default_str();
  sub.add_flag("--compat-truncate-corners", compat_truncate_corners,
               "score against ground-truth corners truncated to integers, and draw GG-CNN maps "
               "around integer centres (GG-CNN's code)");
}

grasp::MatchOptions MetricFlags::matchOptions() const {
  grasp::MatchOptions m;
  m.iou = iou_method == "raster" ? grasp::IouMethod::kRaster : grasp::IouMethod::kExact;
  m.compat_truncate_corners = compat_truncate_corners;
  return m;
}

void DecodeFlags::add(CLI::App& sub) {
  sub.add_option("--decode-sigma", sigma,
                 "ORANGE models: GG-CNN's Gaussian filter on each bin before the argmax, in "
                 "pixels (0: the paper's raw argmax; default: the model card's)")
      ->check(CLI::NonNegativeNumber);
}

void DecodeFlags::apply(orange::ModelCard& card) const {
  if (sigma >= 0) card.decode_sigma = sigma;
}

void OverrideFlags::add(CLI::App& sub) {
  sub.add_option("--set", sets,
                 "KEY.PATH=VALUE: replace or add one of the scenario file's values (repeatable; "
                 "e.g. --set object_friction=0.3 --set physics.right.solver_iterations=40)")
      ->allow_extra_args(false);
}

std::vector<ConfigOverride> OverrideFlags::overrides() const {
  std::vector<ConfigOverride> out;
  for (const std::string& s : sets) out.push_back(parseOverride(s));
  return out;
}

grasp::HitRule MetricFlags::hitRule() const {
  if (hit == "inclusive") return grasp::HitRule::kInclusive;
  if (hit == "orange-floor") return grasp::HitRule::kOrangeFloor;
  return grasp::HitRule::kStrict;
}

void addOverwriteFlag(CLI::App& sub, bool& overwrite, const std::string& what) {
  sub.add_flag("--overwrite", overwrite,
               "replace what the " + what +
                   " holds (it is emptied first); without it a folder that holds anything is "
                   "refused");
}

void prepareOut(const std::string& dir, bool overwrite) {
  prepareOutputFolder(dir, overwrite ? ExistingOutput::kOverwrite : ExistingOutput::kRefuse);
}

}  // namespace orangesim::cli
