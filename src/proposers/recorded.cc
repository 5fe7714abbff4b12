#include "proposers/recorded.h"

#include <utility>

#include "core/error.h"

namespace orangesim::proposers {
namespace {

// A recorded rectangle as a proposal: no bin, no score of its own.
grasp::DecodedGrasp asProposal(const grasp::GraspRect& rect) {
  grasp::DecodedGrasp g;
  g.rect = rect;
  g.score = 1;
  g.bin = -1;
  return g;
}

void checkDepth(const trial::DepthView& view) {
  if (view.depth.type() != CV_32F)
    throw Error("grasp proposer: the depth image must be CV_32F metres");
}

}  // namespace

AnnotationProposer::AnnotationProposer(const grasp::Dataset& dataset) : dataset_(dataset) {
  for (std::size_t i = 0; i < dataset.size(); ++i) index_.emplace(dataset.samples()[i].name, i);
}

std::vector<grasp::DecodedGrasp> AnnotationProposer::propose(const trial::DepthView& view) const {
  checkDepth(view);
  const auto it = index_.find(view.name);
  if (it == index_.end()) return {};
  const std::vector<grasp::GraspRect> g = dataset_.grasps(it->second);
  if (g.empty()) return {};
  return {asProposal(g.front())};
}

PredictionProposer::PredictionProposer(grasp::Predictions predictions, std::string source)
    : predictions_(std::move(predictions)), source_(std::move(source)) {}

std::vector<grasp::DecodedGrasp> PredictionProposer::propose(const trial::DepthView& view) const {
  checkDepth(view);
  const auto it = predictions_.by_image.find(view.name);
  if (it == predictions_.by_image.end() || it->second.empty()) return {};
  return {asProposal(it->second.front())};
}

ScriptedProposer::ScriptedProposer(Script script, std::string description)
    : script_(std::move(script)), description_(std::move(description)) {}

std::vector<grasp::DecodedGrasp> ScriptedProposer::propose(const trial::DepthView& view) const {
  checkDepth(view);
  return script_(view);
}

}  // namespace orangesim::proposers
