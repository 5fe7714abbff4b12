#include "experiment/sgt.h"

#include <chrono>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "core/progress.h"
#include "grasp/image_io.h"

namespace orangesim::experiment {

namespace fs = std::filesystem;

GraspProposer oracleProposer(const grasp::Dataset& dataset) {
  return [&dataset](const SgtImage& image) -> std::optional<grasp::GraspRect> {
    const std::vector<grasp::GraspRect> g = dataset.grasps(std::size_t(image.index));
    if (g.empty()) return std::nullopt;
    return g.front();
  };
}

GraspProposer predictionProposer(const grasp::Predictions& predictions) {
  return [&predictions](const SgtImage& image) -> std::optional<grasp::GraspRect> {
    const auto it = predictions.by_image.find(image.sample->name);
    if (it == predictions.by_image.end() || it->second.empty()) return std::nullopt;
    return it->second.front();
  };
}

SgtSummary runSgt(const grasp::Dataset& dataset, const std::string& root, const SgtOptions& o,
                  const GraspProposer& propose) {
  const auto start = std::chrono::steady_clock::now();
  SgtSummary summary;
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(o.indices.size(), "sgt", "img");
  for (int index : o.indices) {
    const grasp::Sample& sample = dataset.samples().at(std::size_t(index));
    const std::string scene_path = sceneFileOf(sample.grasps);
    if (!fs::exists(scene_path))
      throw Error(scene_path +
                  ": no scene file (the SGT needs a dataset made by `orangesim "
                  "dataset generate`)");
    SgtImage image{index, &sample, dataset.depth(std::size_t(index)), readSceneFile(scene_path)};
    SgtRecord r;
    r.image = sample.name;
    r.family = image.scene.family;
    const std::optional<grasp::GraspRect> rect = propose(image);
    GraspCandidate g;
    if (!rect) {
      r.reason = "no grasp";
    } else if (!graspFromRect(*rect, image.depth,
                              render::Camera(image.scene.intrinsics, image.scene.camera_pose),
                              image.scene.candidates, g)) {
      r.proposed = true;
      r.reason = "no depth at the centre, or the pads cannot reach down";
    } else {
      r.proposed = true;
      g.jaw_cm = o.jaw_cm;
      const GraspTrials trials(image.scene.scene, root, image.scene.trial, {o.jaw_cm});
      const TrialOutcome t = trials.run(g);
      r.success = t.success;
      r.reason = t.reason;
    }
    summary.successes += r.success;
    auto& family = summary.by_family[r.family];
    family.first += r.success;
    family.second += 1;
    summary.records.push_back(r);
    if (bar) {
      bar->setStatus(fmt::format("{:.1f} % success", 100 * summary.rate()));
      bar->advance();
    }
  }
  if (bar) bar->finish();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::string sgtTable(const SgtSummary& s, const std::string& method) {
  std::string out =
      fmt::format("| {} | images | successes | rate |\n| --- | --- | --- | --- |\n", method);
  out +=
      fmt::format("| all | {} | {} | {:.1f} % |\n", s.records.size(), s.successes, 100 * s.rate());
  for (const auto& [family, counts] : s.by_family)
    out += fmt::format("| {} | {} | {} | {:.1f} % |\n", family, counts.second, counts.first,
                       100.0 * counts.first / std::max(1, counts.second));
  return out;
}

}  // namespace orangesim::experiment
