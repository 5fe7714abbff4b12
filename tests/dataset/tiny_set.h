// The tests' smallest generated set: two top-down 128 px images, a box and a cylinder, a few
// candidates each, made in `out`.
#pragma once

#include <string>
#include <vector>

#include "dataset/dataset_generation.h"

namespace orangesim::testing {

// `shard` K of `shards` (dataset generate --shard K/N) makes only every Nth object.
inline void makeTinySet(const std::string& out, const std::string& root, int centers,
                        const std::vector<int>& jaws, int shard = 1, int shards = 1) {
  dataset::DatasetOptions o;
  o.out = out;
  o.images = 2;
  o.views = 1;
  o.families = {dataset::ObjectFamily::kBox, dataset::ObjectFamily::kCylinder};
  o.image_size = 128;
  o.candidates.centers = centers;
  o.candidates.angles = 2;
  o.jaws = jaws;
  o.progress = false;
  o.shard_index = shard;
  o.shard_count = shards;
  dataset::generateDataset(o, root);
}

}  // namespace orangesim::testing
