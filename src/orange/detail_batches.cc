#include "orange/detail_batches.h"

#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "orange/preprocess.h"

namespace orangesim::orange::internal {

namespace fs = std::filesystem;

const PreparedImage& ImageCache::get(int index) {
  std::optional<PreparedImage>& slot = images_[std::size_t(index)];
  if (slot) return *slot;
  PreparedImage p = prepare(index);
  const std::size_t bytes = p.depth.total() * p.depth.elemSize();
  if (used_ + bytes <= budget_) {
    used_ += bytes;
    slot = std::move(p);
    return *slot;
  }
  scratch_ = std::move(p);
  return scratch_;
}

PreparedImage ImageCache::prepare(int index) const {
  try {
    const cv::Mat depth = dataset_.depth(std::size_t(index));
    const int crop =
        extent_ > 0 ? metricCrop(depth, extent_, dataset_.focalLength(std::size_t(index))) : crop_;
    NetworkInput in = prepareDepth(depth, size_, crop);
    return {in.depth, in.view, dataset_.grasps(std::size_t(index))};
  } catch (const Error& e) {
    throw aboutFile(dataset_.depthFile(std::size_t(index)), e);
  }
}

std::vector<int> spread(const std::vector<int>& all, int count) {
  if (count <= 0 || std::size_t(count) >= all.size()) return all;
  std::vector<int> picked;
  for (int k = 0; k < count; ++k)
    picked.push_back(all[std::size_t(double(k) * double(all.size()) / count)]);
  return picked;
}

Batch makeBatch(ImageCache& cache, grasp::MapBuilder& builder, const ModelCard& card,
                const std::vector<int>& indices, std::size_t begin, std::size_t end) {
  std::vector<cv::Mat> depths;
  std::vector<grasp::OrangeMaps> orange;
  std::vector<grasp::GgcnnMaps> ggcnn;
  Batch b;
  for (std::size_t k = begin; k < end; ++k) {
    const PreparedImage& image = cache.get(indices[k]);
    depths.push_back(image.depth);
    b.views.push_back(image.view);
    b.grasps.push_back(image.grasps);
    std::vector<grasp::GraspRect> in_map;
    for (const grasp::GraspRect& g : image.grasps) in_map.push_back(image.view.toMap(g));
    if (card.network.heads == Heads::kOrange) {
      builder.buildOrange(in_map, orange.emplace_back());
    } else {
      builder.buildGgcnn(in_map, ggcnn.emplace_back());
    }
  }
  b.depth = depthBatch(depths);
  b.targets = card.network.heads == Heads::kOrange ? orangeTargets(orange) : ggcnnTargets(ggcnn);
  return b;
}

namespace {

// The options a set's generation.json records, or "" for a folder without a readable one.
std::string generationOptions(const fs::path& dir) {
  std::ifstream in(dir / "generation.json");
  if (!in) return "";
  try {
    return nlohmann::json::parse(in).dump();
  } catch (const nlohmann::json::exception&) {
    return "";
  }
}

}  // namespace

std::string datasetDescription(const std::string& folder) {
  const fs::path dir = fs::path(folder).lexically_normal();
  const std::string name =
      (dir.has_filename() ? dir.filename() : dir.parent_path().filename()).string();
  const std::string options = generationOptions(dir);
  if (!options.empty()) return name + ", made by `orangesim dataset generate` with " + options;
  // A tree of generated sets (one on the plane and one on tables, say): each by its options, in
  // name order.
  std::map<std::string, std::string> sets;  // folder name -> its options
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_directory()) continue;
    std::string set_options = generationOptions(entry.path());
    if (!set_options.empty()) sets[entry.path().filename().string()] = std::move(set_options);
  }
  if (sets.empty()) return name;
  std::string text = name + ", the sets";
  for (const auto& [set, set_options] : sets)
    text += fmt::format("{} {}, made by `orangesim dataset generate` with {}",
                        set == sets.begin()->first ? "" : ";", set, set_options);
  return text;
}

}  // namespace orangesim::orange::internal
