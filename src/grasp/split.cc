#include "grasp/split.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim::grasp {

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
  // Group images by object; a std::map keeps the groups in sorted name order.
  std::map<std::string, std::vector<int>> groups;
  for (std::size_t i = 0; i < dataset.size(); ++i) {
    const Sample& s = dataset.samples()[i];
    groups[s.object.empty() ? s.name : s.object].push_back(int(i));
  }
  const int n = int(groups.size());
  const double train_fraction = options.val_is_test ? options.train + options.val : options.train;
  const int n_train = int(std::lround(train_fraction * n));
  const int n_val = options.val_is_test ? 0 : int(std::lround(options.val * n));
  const int n_test = n - n_train - n_val;
  if (n_train < 1 || n_test < 1 || (!options.val_is_test && n_val < 1)) {
    throw Error(fmt::format(
        "split: {} objects in {} give {} for training, {} for validation and {} for testing; "
        "every part needs at least one (use more objects or other fractions)",
        n, dataset.root(), n_train, options.val_is_test ? n_test : n_val, n_test));
  }
  DatasetSplit split;
  split.objects = n;
  int k = 0;
  for (const auto& [object, images] : groups) {
    std::vector<int>& part = k < n_train           ? split.train
                             : k < n_train + n_val ? split.val
                                                   : split.test;
    part.insert(part.end(), images.begin(), images.end());
    ++k;
  }
  if (options.val_is_test) split.val = split.test;
  for (auto* p : {&split.train, &split.val, &split.test}) std::sort(p->begin(), p->end());
  return split;
}

}  // namespace orangesim::grasp
