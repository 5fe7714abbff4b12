// dataset: the shards of a generated set (DatasetOptions::shard_index, `dataset generate
// --shard K/N`) joined into the one set an unsharded run makes, every image there exactly once.
#pragma once

#include <string>
#include <vector>

namespace orangesim::dataset {

struct MergeSummary {
  int images = 0, objects = 0, files = 0;
};

// Links (hard links, else copies) every shard's object folders into `out`, with one
// generation.json (the shards' options, which must agree but for the shard) and one
// generation_log.jsonl in image order. Throws Error, before writing anything, when the shards'
// options differ, an image is missing or made twice, a file would be written twice with other
// contents, or `out` is one of the shards.
MergeSummary mergeDatasets(const std::vector<std::string>& shards, const std::string& out);

}  // namespace orangesim::dataset
