#include "proposers/orange_proposer.h"

#include "core/error.h"
#include "orange/preprocess.h"

namespace orangesim::proposers {

OrangeProposer::OrangeProposer(std::shared_ptr<const orange::Model> model, std::string folder,
                               int threads, orange::Precision precision)
    : model_(std::move(model)),
      folder_(std::move(folder)),
      predictor_(std::make_unique<orange::Predictor>(*model_, threads, precision)) {}

void OrangeProposer::keepPeaks(const grasp::PeakOptions& peaks) { predictor_->keepPeaks(peaks); }

std::unique_ptr<OrangeProposer> OrangeProposer::load(const std::string& folder, int threads) {
  return std::make_unique<OrangeProposer>(
      std::make_shared<const orange::Model>(orange::Model::load(folder)), folder, threads);
}

std::vector<grasp::DecodedGrasp> OrangeProposer::propose(const trial::DepthView& view) const {
  // A view of nothing has no grasp (the network would be shown an all-zero image). A metric
  // crop is sized from the depth, so it needs some first.
  const orange::ModelCard& card = model_->card();
  if (card.input_extent > 0 && !orange::cropSeesDepth(view.depth, 0)) return {};
  const int crop = orange::modelCrop(card, view.depth, view.camera.intrinsics().fx);
  if (!orange::cropSeesDepth(view.depth, crop)) return {};
  orange::Prediction p = predictor_->predict(view.depth, crop);
  if (!p.per_bin.empty()) {
    std::vector<grasp::DecodedGrasp> out = std::move(p.per_bin);
    out.insert(out.end(), p.runners_up.begin(), p.runners_up.end());
    return out;
  }
  if (p.best) return {*p.best};
  return {};
}

std::unique_ptr<OrangeProposer> loadPerBinProposer(const std::string& folder,
                                                   const grasp::PeakOptions& peaks) {
  std::unique_ptr<OrangeProposer> p = OrangeProposer::load(folder, 1);
  if (p->model().card().network.heads != orange::Heads::kOrange)
    throw Error(folder + ": the robot experiment needs a model with ORANGE maps (per-bin grasps)");
  p->keepPeaks(peaks);
  return p;
}

}  // namespace orangesim::proposers
