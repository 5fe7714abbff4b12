// cli: option groups shared by several subcommands (dataset and metric settings), so each is
// declared once.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/config.h"
#include "grasp/dataset.h"
#include "grasp/metric.h"
#include "orange/model.h"

namespace orangesim::cli {

// Where robots/, objects/ and experiments/ are: $ORANGESIM_ROOT, else the source tree this
// binary was built from.
std::string defaultProjectRoot();

// The model a command runs when --model is not given: the shipped one, models/default under the
// project root (scripts/train-default-model.sh reproduces it). Returns `given` when it is set;
// throws Error naming the way out when neither exists.
std::string modelFolderOrDefault(const std::string& given);

// --overwrite for a command whose --out folder is refused when it holds anything (see
// prepareOutputFolder); the flag tells it to empty the folder first.
void addOverwriteFlag(CLI::App& sub, bool& overwrite, const std::string& what = "--out folder");
// prepareOutputFolder for such a command: emptied with --overwrite, refused when used without.
void prepareOut(const std::string& dir, bool overwrite);

// --dataset (required, an existing folder) and --format (auto-detected by default).
struct DatasetFlags {
  std::string folder;
  std::string format = "auto";
  std::string depth = "model";  // with addDepth: perfect, stereo, or the model's own

  void add(CLI::App& sub);
  // --depth, for the commands that run a model on the images.
  void addDepth(CLI::App& sub);
  // The set, reading the depth --depth names: "model" is `model_depth`, the depth the model
  // that will see the images was trained on.
  grasp::Dataset open(grasp::DepthSource model_depth = grasp::DepthSource::kPerfect) const;
  // Sets an open set's depth as open() does.
  void useDepth(grasp::Dataset& d, grasp::DepthSource model_depth) const;
};

// --iou-method and --hit, parsed into grasp::MatchOptions and grasp::HitRule.
struct MetricFlags {
  std::string iou_method = "exact";
  std::string hit = "strict";
  bool compat_truncate_corners = false;

  void add(CLI::App& sub);
  grasp::MatchOptions matchOptions() const;
  grasp::HitRule hitRule() const;
};

// --decode-sigma: the filter of ORANGE's decoding, over the model card's own.
struct DecodeFlags {
  double sigma = -1;  // < 0: the card's

  void add(CLI::App& sub);
  void apply(orange::ModelCard& card) const;
};

// --set KEY.PATH=VALUE (repeatable): a scenario value replaced or added before the file is read.
struct OverrideFlags {
  std::vector<std::string> sets;

  void add(CLI::App& sub);
  // Throws Error for a malformed one (no '=', an empty key or value).
  std::vector<ConfigOverride> overrides() const;
};

}  // namespace orangesim::cli
