#include "grasp/evaluation.h"

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/error.h"
#include "grasp/jacquard.h"
#include "grasp/parse_number.h"

namespace orangesim::grasp {
namespace fs = std::filesystem;

Predictions readPredictions(const std::string& path) {
  Predictions p;
  if (fs::is_directory(path)) {
    const std::string suffix = "_grasps.txt";
    for (const auto& e : fs::recursive_directory_iterator(path)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name.size() <= suffix.size() ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
        continue;
      }
      auto& list = p.by_image[name.substr(0, name.size() - suffix.size())];
      auto grasps = readJacquardGrasps(e.path().string());
      list.insert(list.end(), grasps.begin(), grasps.end());
    }
    if (p.by_image.empty()) throw Error("no *_grasps.txt prediction files under " + path);
    return p;
  }
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open predictions (a directory or a file)");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string t = internal::trimmed(line);
    if (t.empty() || t[0] == '#') continue;
    const auto space = t.find_first_of(" \t");
    if (space == std::string::npos) {
      throw fileError(path, n, "expected 'image_name x;y;theta;opening;jaw'");
    }
    p.by_image[t.substr(0, space)].push_back(parseJacquardLine(t.substr(space + 1), path, n));
  }
  if (p.by_image.empty()) throw fileError(path, 0, "holds no predictions");
  return p;
}

EvaluationResult evaluatePredictions(const Dataset& dataset, const Predictions& predictions,
                                     const MatchOptions& match, HitRule rule,
                                     double custom_threshold) {
  EvaluationResult r;
  for (std::size_t i = 0; i < dataset.size(); ++i) {
    ImageEvaluation e;
    e.image = dataset.samples()[i].name;
    const auto it = predictions.by_image.find(e.image);
    if (it != predictions.by_image.end() && !it->second.empty()) {
      e.predicted = true;
      r.extra += it->second.size() - 1;
      e.match = bestMatch(it->second.front(), dataset.grasps(i), match);
    } else {
      ++r.missing;
    }
    r.accuracy.add(e.match.best_iou, rule);
    r.hits_at_custom += isHit(e.match.best_iou, custom_threshold, rule);
    r.images.push_back(e);
  }
  for (const auto& [name, grasps] : predictions.by_image) {
    if (dataset.find(name) < 0) r.unknown.push_back(name);
  }
  return r;
}

std::string perImageCsv(const EvaluationResult& r) {
  std::string out = "image,best_iou,angle_diff_deg\n";
  for (const auto& e : r.images) {
    out += e.predicted ? fmt::format("{},{:.6f},{:.4f}\n", e.image, e.match.best_iou,
                                     e.match.angle_diff * 180.0 / kPi)
                       : fmt::format("{},0,\n", e.image);
  }
  return out;
}

}  // namespace orangesim::grasp
