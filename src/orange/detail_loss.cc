#include "orange/detail_loss.h"

namespace orangesim::orange::internal {

namespace {

// Mean squared error over the pixels where `mask` is 1 (0 where it has none).
torch::Tensor maskedMse(const torch::Tensor& out, const torch::Tensor& target,
                        const torch::Tensor& mask) {
  return ((out - target).square() * mask).sum() / mask.sum().clamp_min(1.0);
}

torch::Tensor regressionTerms(const HeadOutputs& out, const Targets& t, bool masked_geometry) {
  namespace F = torch::nn::functional;
  const torch::Tensor quality = F::mse_loss(out.quality, t.quality);
  if (!masked_geometry)
    return quality + F::mse_loss(out.cos, t.cos) + F::mse_loss(out.sin, t.sin) +
           F::mse_loss(out.width, t.width);
  const torch::Tensor on_grasp = (t.quality > 0).to(out.quality.scalar_type());
  return quality + maskedMse(out.cos, t.cos, on_grasp) + maskedMse(out.sin, t.sin, on_grasp) +
         maskedMse(out.width, t.width, on_grasp);
}

double value(const torch::Tensor& t) { return t.defined() ? t.item<double>() : 0.0; }

}  // namespace

LossTerms orangeLoss(const HeadOutputs& out, const Targets& t, const LossSwitches& on) {
  namespace F = torch::nn::functional;
  const double bins = double(out.quality.size(1));
  torch::Tensor regression, orientation, graspability, attention;
  if (on.regression) regression = bins * regressionTerms(out, t, on.masked_geometry);
  if (on.orientation)
    orientation = F::binary_cross_entropy_with_logits(out.orientation, t.occupancy);
  if (on.graspability)
    graspability = F::binary_cross_entropy_with_logits(out.graspability, t.graspability);
  if (on.attention)
    attention = bins * F::mse_loss(out.quality * torch::sigmoid(out.orientation), t.quality);
  LossTerms terms;
  terms.total = torch::zeros({}, out.quality.options());
  for (const torch::Tensor* term : {&regression, &orientation, &graspability, &attention}) {
    if (term->defined()) terms.total = terms.total + *term;
  }
  terms.regression = value(regression);
  terms.orientation = value(orientation);
  terms.graspability = value(graspability);
  terms.attention = value(attention);
  return terms;
}

LossTerms ggcnnLoss(const HeadOutputs& out, const Targets& t, const LossSwitches& on) {
  LossTerms terms;
  terms.total = regressionTerms(out, t, on.masked_geometry);
  terms.regression = value(terms.total);
  return terms;
}

}  // namespace orangesim::orange::internal
