#include "dataset/dataset_merge.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/jsonl.h"
#include "core/text_file.h"

namespace orangesim::dataset {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A shard's options without its shard (and the whole set's image count, which it records).
json shardOptions(const std::string& shard, int* images = nullptr) {
  const fs::path path = fs::path(shard) / "generation.json";
  if (!fs::exists(path)) throw Error(path.string() + ": no generation.json (not a generated set)");
  json j;
  try {
    j = json::parse(readTextFile(path));
  } catch (const json::exception& e) {
    throw Error(path.string() + ": unreadable (" + e.what() + ")");
  }
  if (!j.contains("shard") || !j.at("shard").is_object())
    throw Error(path.string() + ": not a shard (made without dataset generate --shard K/N)");
  if (images) *images = j.at("shard").at("images").get<int>();
  j.erase("shard");
  return j;
}

struct Plan {
  std::map<fs::path, fs::path> files;  // destination (relative) -> source
  std::map<int, json> records;         // image index -> its log record
};

void planShard(const std::string& shard, Plan& plan) {
  for (const json& r : readJsonLines(shard + "/generation_log.jsonl")) {
    const int index = r.at("index").get<int>();
    if (!plan.records.emplace(index, r).second)
      throw Error(fmt::format("dataset merge: image {} ({}) is in two shards (the second: {})",
                              index, r.value("name", "?"), shard));
  }
  for (const auto& entry : fs::recursive_directory_iterator(shard)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), shard);
    if (rel.parent_path().empty()) continue;  // generation.json, the log: merged below
    const auto [it, fresh] = plan.files.emplace(rel, entry.path());
    if (!fresh && readTextFile(it->second) != readTextFile(entry.path()))
      throw Error(fmt::format("dataset merge: {} differs between {} and {}", rel.string(),
                              it->second.string(), entry.path().string()));
  }
}

void linkOrCopy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to.parent_path(), ec);
  if (fs::exists(to)) fs::remove(to);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

MergeSummary mergeDatasets(const std::vector<std::string>& shards, const std::string& out) {
  if (shards.empty()) throw Error("dataset merge: no shard folders given");
  int images = 0;
  const json options = shardOptions(shards.front(), &images);
  Plan plan;
  for (const std::string& shard : shards) {
    if (fs::exists(out) && fs::equivalent(shard, out))
      throw Error("dataset merge: the output folder " + out + " is one of the shards");
    int shard_images = 0;
    if (shardOptions(shard, &shard_images) != options || shard_images != images)
      throw Error("dataset merge: " + shard + " was made with other options than " +
                  shards.front() + " (compare their generation.json)");
    planShard(shard, plan);
  }
  std::vector<int> missing;
  for (int i = 0; i < images; ++i)
    if (!plan.records.count(i)) missing.push_back(i);
  if (!missing.empty())
    throw Error(
        fmt::format("dataset merge: {} of {} images are missing (the first: image {}); "
                    "go on with their shards (--resume)",
                    missing.size(), images, missing.front()));
  std::set<std::string> names;
  for (const auto& [rel, from] : plan.files) names.insert(rel.filename().string());
  for (const auto& [index, r] : plan.records) {
    if (index >= images)
      throw Error(fmt::format("dataset merge: image {} is not one of the set's", index));
    const std::string grasps = r.at("name").get<std::string>() + "_grasps.txt";
    if (!names.count(grasps))
      throw Error(fmt::format("dataset merge: image {} is logged but has no {}", index, grasps));
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(out + ": cannot create: " + ec.message());
  MergeSummary s;
  std::set<fs::path> objects;
  for (const auto& [rel, from] : plan.files) {
    linkOrCopy(from, fs::path(out) / rel);
    objects.insert(*rel.begin());
    ++s.files;
  }
  std::ostringstream log;
  for (const auto& [index, r] : plan.records) log << r.dump() << "\n";
  writeFileAtomically(out + "/generation_log.jsonl", log.str());
  writeFileAtomically(out + "/generation.json", options.dump(1) + "\n");
  s.images = int(plan.records.size());
  s.objects = int(objects.size());
  return s;
}

}  // namespace orangesim::dataset
