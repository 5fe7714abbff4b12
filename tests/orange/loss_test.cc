// ORANGE's loss: zero gradient at a perfect prediction, each switch removes exactly its term.
#include "orange/detail_loss.h"

#include <gtest/gtest.h>

namespace orangesim::orange::internal {
namespace {

constexpr int kBins = 3, kSize = 16;

// Binary occupancy and graspability, soft quality, angles and widths, as maps look.
Targets someTargets() {
  torch::manual_seed(4);
  Targets t;
  t.occupancy = (torch::rand({2, kBins, kSize, kSize}) > 0.7).to(torch::kFloat);
  t.graspability = std::get<0>(t.occupancy.max(1, true));
  t.quality = t.occupancy * (0.9 + 0.1 * torch::rand({2, kBins, kSize, kSize}));
  const torch::Tensor angle = 3.0 * torch::rand({2, kBins, kSize, kSize}) - 1.5;
  t.cos = torch::where(t.occupancy > 0, torch::cos(2 * angle), torch::ones_like(angle));
  t.sin = torch::where(t.occupancy > 0, torch::sin(2 * angle), torch::zeros_like(angle));
  t.width = t.occupancy * torch::rand({2, kBins, kSize, kSize});
  return t;
}

// A prediction equal to the targets; logits of +-30 for the binary maps (sigmoid within 1e-13).
HeadOutputs perfect(const Targets& t) {
  HeadOutputs o;
  o.quality = t.quality.clone().requires_grad_(true);
  o.cos = t.cos.clone().requires_grad_(true);
  o.sin = t.sin.clone().requires_grad_(true);
  o.width = t.width.clone().requires_grad_(true);
  o.orientation = (60 * t.occupancy - 30).requires_grad_(true);
  o.graspability = (60 * t.graspability - 30).requires_grad_(true);
  return o;
}

TEST(OrangeLoss, ZeroGradientAtAPerfectPrediction) {
  const Targets t = someTargets();
  HeadOutputs o = perfect(t);
  const LossTerms loss = orangeLoss(o, t, {});
  EXPECT_LT(loss.total.item<double>(), 1e-10);
  loss.total.backward();
  for (const torch::Tensor* p :
       {&o.quality, &o.cos, &o.sin, &o.width, &o.orientation, &o.graspability})
    EXPECT_LT(p->grad().abs().max().item<double>(), 1e-10);
}

TEST(OrangeLoss, EachSwitchRemovesItsTermOnly) {
  const Targets t = someTargets();
  torch::manual_seed(5);
  HeadOutputs o;
  for (torch::Tensor* p : {&o.quality, &o.cos, &o.sin, &o.width, &o.orientation})
    *p = torch::randn({2, kBins, kSize, kSize});
  o.graspability = torch::randn({2, 1, kSize, kSize});
  const LossTerms all = orangeLoss(o, t, {});
  EXPECT_NEAR(all.total.item<double>(),
              all.regression + all.orientation + all.graspability + all.attention, 1e-5);
  for (double term : {all.regression, all.orientation, all.graspability, all.attention})
    EXPECT_GT(term, 0.01);
  auto without = [&](bool LossSwitches::*term) {
    LossSwitches s;
    s.*term = false;
    return orangeLoss(o, t, s);
  };
  EXPECT_NEAR(without(&LossSwitches::regression).total.item<double>(),
              all.total.item<double>() - all.regression, 1e-5);
  EXPECT_NEAR(without(&LossSwitches::orientation).total.item<double>(),
              all.total.item<double>() - all.orientation, 1e-5);
  EXPECT_NEAR(without(&LossSwitches::graspability).total.item<double>(),
              all.total.item<double>() - all.graspability, 1e-5);
  EXPECT_NEAR(without(&LossSwitches::attention).total.item<double>(),
              all.total.item<double>() - all.attention, 1e-5);
  // The regression term is N times the four mean squared errors.
  namespace F = torch::nn::functional;
  const double mse = (F::mse_loss(o.quality, t.quality) + F::mse_loss(o.cos, t.cos) +
                      F::mse_loss(o.sin, t.sin) + F::mse_loss(o.width, t.width))
                         .item<double>();
  EXPECT_NEAR(all.regression, kBins * mse, 1e-5);
}

TEST(GgcnnLoss, IsTheFourMeanSquaredErrors) {
  Targets t;
  for (torch::Tensor* p : {&t.quality, &t.cos, &t.sin, &t.width}) *p = torch::zeros({1, 1, 4, 4});
  HeadOutputs o;
  for (torch::Tensor* p : {&o.quality, &o.cos, &o.sin, &o.width}) *p = torch::ones({1, 1, 4, 4});
  EXPECT_NEAR(ggcnnLoss(o, t, {}).total.item<double>(), 4.0, 1e-9);
}

// Masked geometry: an angle or opening error off the grasps costs nothing, one on a grasp costs
// its mean over the grasp pixels; the quality error counts everywhere either way.
TEST(MaskedGeometry, ScoresAngleAndWidthOnGraspPixelsOnly) {
  Targets t;
  for (torch::Tensor* p : {&t.quality, &t.sin, &t.width}) *p = torch::zeros({1, 1, 4, 4});
  t.cos = torch::ones({1, 1, 4, 4});
  t.quality.index_put_({0, 0, 0, 0}, 1.0);  // one grasp pixel of 16
  t.width.index_put_({0, 0, 0, 0}, 0.4);
  HeadOutputs o;
  o.quality = t.quality.clone();
  o.cos = t.cos.clone();
  o.sin = torch::full({1, 1, 4, 4}, 0.5);  // wrong everywhere
  o.width = torch::zeros({1, 1, 4, 4});    // right off the grasp, 0.4 short on it
  LossSwitches masked;
  masked.masked_geometry = true;
  EXPECT_NEAR(ggcnnLoss(o, t, masked).total.item<double>(), 0.25 + 0.16, 1e-6);
  EXPECT_NEAR(ggcnnLoss(o, t, {}).total.item<double>(), 0.25 + 0.16 / 16, 1e-6);
  // A quality error off the grasp still counts.
  o.quality.index_put_({0, 0, 3, 3}, 0.8);
  EXPECT_NEAR(ggcnnLoss(o, t, masked).total.item<double>(), 0.25 + 0.16 + 0.64 / 16, 1e-6);
  // No grasp in the batch: the geometry terms are 0, not NaN (the predicted grasp pixel's
  // quality of 1 is now an error too).
  t.quality.zero_();
  EXPECT_NEAR(ggcnnLoss(o, t, masked).total.item<double>(), (0.64 + 1.0) / 16, 1e-6);
}

}  // namespace
}  // namespace orangesim::orange::internal
