// grasp: an object-wise train / validation / test split of a dataset, so that no object seen in
// training is scored, and the validation images that steer training are not the test images.
// The reference code validated on its test set; that is offered only as a named option.
#pragma once

#include <string>
#include <vector>

#include "grasp/dataset.h"

namespace orangesim::grasp {

struct SplitOptions {
  double train = 0.8;  // fraction of the objects
  double val = 0.1;    // the rest is the test set
  // The reference code's split: train on train + val of the objects, test on the rest, and
  // validate on that same test set (its results are then tuned on the test images).
  bool val_is_test = false;
};

// Image indices of each part, in dataset order.
struct DatasetSplit {
  std::vector<int> train, val, test;
  int objects = 0;  // object groups the split was made over
  // "train", "val", "test" or "all"; throws Error naming the choices for anything else.
  std::vector<int> part(const std::string& name) const;
};

// Objects are taken in sorted name order (the usual Jacquard split: the sorted file list, first
// part train, last part test), the first round(train * n) for training, the next round(val * n)
// for validation. A tree holding several sets (folders of object folders) splits each set so on
// its own, and its parts are the unions. Cornell has no object folders: each image is its own
// group. Throws Error for fractions outside [0, 1], or fractions or too few objects that leave a
// part empty.
DatasetSplit splitByObject(const Dataset& dataset, const SplitOptions& options = {});

}  // namespace orangesim::grasp
