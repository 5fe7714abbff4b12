#include "dataset/sgt.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/progress.h"
#include "dataset/annotation_trial.h"
#include "dataset/confirm.h"
#include "dataset/scene_file.h"

namespace orangesim::dataset {
namespace {

namespace fs = std::filesystem;

// One image's test: propose, place, execute.
SgtRecord testImage(const grasp::Dataset& dataset, int index, const std::string& root,
                    const SgtOptions& o, const trial::GraspProposer& proposer) {
  const grasp::Sample& sample = dataset.samples().at(std::size_t(index));
  const std::string scene_path = sceneFileOf(sample.grasps);
  if (!fs::exists(scene_path))
    throw Error(scene_path +
                ": no scene file (the SGT needs a dataset made by `orangesim dataset generate`)");
  const SceneFile scene = readSceneFile(scene_path);
  const trial::DepthView view{dataset.depth(std::size_t(index)),
                              render::Camera(scene.intrinsics, scene.camera_pose), sample.name};
  SgtRecord r;
  r.image = sample.name;
  r.family = scene.family;
  std::vector<grasp::DecodedGrasp> ranked = trial::rankedProposals(proposer, view);
  if (!o.first_placeable && ranked.size() > 1) ranked.resize(1);
  Rng rng = streamRng(imageSeed(o.seed, sample.name), 1);
  trial::PlacedGrasp g;
  bool placed = false;
  for (std::size_t k = 0; k < ranked.size() && !placed; ++k) {
    grasp::GraspRect rect = ranked[k].rect;
    if (o.jitter > 0 || o.turn > 0) {
      const double d = trial::centreDepth(view.depth, rect.center.row, rect.center.col);
      rect = jitteredRect(rect, d, scene.intrinsics.fx, o.jitter, o.turn, rng);
    }
    placed = trial::graspFromRect(rect, view.depth, view.camera, scene.candidates.placement, g,
                                  scene.candidates.aim());
    r.rank = int(k);
  }
  if (ranked.empty()) {
    r.reason = "no grasp";
  } else if (!placed) {
    r.proposed = true;
    r.reason = "no depth at the centre, or the pads cannot reach down";
  } else {
    r.proposed = true;
    const GraspTrials trials(scene.scene, root, scene.trial, {o.jaw_cm});
    const TrialOutcome t = trials.run(g, o.jaw_cm);
    r.success = t.success;
    r.reason = t.reason;
  }
  return r;
}

void count(SgtSummary& summary, const SgtRecord& r) {
  summary.successes += r.success;
  auto& family = summary.by_family[r.family];
  family.first += r.success;
  family.second += 1;
  summary.records.push_back(r);
}

}  // namespace

SgtSummary runSgt(const grasp::Dataset& dataset, const std::string& root, const SgtOptions& o,
                  const trial::GraspProposer& proposer) {
  const auto start = std::chrono::steady_clock::now();
  SgtSummary summary;
  std::optional<ProgressBar> bar;
  if (o.progress) bar.emplace(o.indices.size(), "sgt", "img");
  for (int index : o.indices) {
    count(summary, testImage(dataset, index, root, o, proposer));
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

void writeSgtFiles(const std::string& out, const SgtSummary& s, const std::string& table) {
  fs::create_directories(out);
  std::ofstream lines(out + "/sgt.jsonl");
  for (const SgtRecord& r : s.records)
    lines << nlohmann::json{{"image", r.image},     {"family", r.family}, {"proposed", r.proposed},
                            {"success", r.success}, {"reason", r.reason}, {"rank", r.rank}}
                 .dump()
          << "\n";
  std::ofstream(out + "/sgt.md") << table;
  if (!lines) throw Error(out + "/sgt.jsonl: cannot write");
}

SgtSummary readSgtRecords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read");
  SgtSummary summary;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      SgtRecord r;
      r.image = j.at("image").get<std::string>();
      r.family = j.at("family").get<std::string>();
      r.proposed = j.at("proposed").get<bool>();
      r.success = j.at("success").get<bool>();
      r.reason = j.at("reason").get<std::string>();
      r.rank = j.value("rank", 0);
      count(summary, r);
    } catch (const nlohmann::json::exception& e) {
      throw Error(fmt::format("{}:{}: not an SGT record ({})", path, number, e.what()));
    }
  }
  return summary;
}

}  // namespace orangesim::dataset
