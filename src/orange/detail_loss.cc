#include "orange/detail_loss.h"

namespace orangesim::orange::internal {

namespace {

torch::Tensor regressionTerms(const HeadOutputs& out, const Targets& t) {
  namespace F = torch::nn::functional;
  return F::mse_loss(out.quality, t.quality) + F::mse_loss(out.cos, t.cos) +
         F::mse_loss(out.sin, t.sin) + F::mse_loss(out.width, t.width);
}

double value(const torch::Tensor& t) { return t.defined() ? t.item<double>() : 0.0; }

}  // namespace

LossTerms orangeLoss(const HeadOutputs& out, const Targets& t, const LossSwitches& on) {
  namespace F = torch::nn::functional;
  const double bins = double(out.quality.size(1));
  torch::Tensor regression, orientation, graspability, attention;
  if (on.regression) regression = bins * regressionTerms(out, t);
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

LossTerms ggcnnLoss(const HeadOutputs& out, const Targets& t) {
  LossTerms terms;
  terms.total = regressionTerms(out, t);
  terms.regression = value(terms.total);
  return terms;
}

}  // namespace orangesim::orange::internal
