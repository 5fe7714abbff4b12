#include "grasp/split.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim::grasp {

namespace fs = std::filesystem;

std::vector<int> DatasetSplit::part(const std::string& name) const {
  if (name == "train") return train;
  if (name == "val") return val;
  if (name == "test") return test;
  if (name == "all") {
    std::vector<int> all(train);
    all.insert(all.end(), val.begin(), val.end());
    all.insert(all.end(), test.begin(), test.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());  // val may be the test set
    return all;
  }
  throw Error("unknown split '" + name + "' (use train, val, test or all)");
}

DatasetSplit splitByObject(const Dataset& dataset, const SplitOptions& options) {
  const bool fractions_ok =
      options.train >= 0 && options.val >= 0 && options.train + options.val <= 1 + 1e-12;
  if (!fractions_ok) {
    throw Error(fmt::format("split: train {} and val {} must be fractions that sum to at most 1",
                            options.train, options.val));
  }
  // Group images by dataset folder (the folder holding the object folders) and by object; a
  // std::map keeps both in sorted name order. Each folder is split on its own, so that a tree of
  // several sets (one made on the plane, one on tables, say) whose object names repeat gives
  // each part the same share of every set, and no object of one set lands in two parts.
  std::map<std::string, std::map<std::string, std::vector<int>>> sets;
  for (std::size_t i = 0; i < dataset.size(); ++i) {
    const Sample& s = dataset.samples()[i];
    if (s.object.empty())
      sets[""][s.name].push_back(int(i));
    else
      sets[fs::path(s.grasps).parent_path().parent_path().string()][s.object].push_back(int(i));
  }
  const double train_fraction = options.val_is_test ? options.train + options.val : options.train;
  DatasetSplit split;
  for (const auto& [set, groups] : sets) {
    const int n = int(groups.size());
    const int n_train = int(std::lround(train_fraction * n));
    const int n_val = options.val_is_test ? 0 : int(std::lround(options.val * n));
    split.objects += n;
    int k = 0;
    for (const auto& [object, images] : groups) {
      std::vector<int>& part = k < n_train           ? split.train
                               : k < n_train + n_val ? split.val
                                                     : split.test;
      part.insert(part.end(), images.begin(), images.end());
      ++k;
    }
  }
  if (split.train.empty() || split.test.empty() || (!options.val_is_test && split.val.empty())) {
    throw Error(fmt::format(
        "split: {} objects in {} give {} images for training, {} for validation and {} for "
        "testing; every part needs at least one (use more objects or other fractions)",
        split.objects, dataset.root(), split.train.size(),
        options.val_is_test ? split.test.size() : split.val.size(), split.test.size()));
  }
  if (options.val_is_test) split.val = split.test;
  for (auto* p : {&split.train, &split.val, &split.test}) std::sort(p->begin(), p->end());
  return split;
}

}  // namespace orangesim::grasp
