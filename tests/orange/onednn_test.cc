// The oneDNN plan computes what the network's own forward pass computes: GG-CNN2 and the U-Net
// (batch norm folded from random running statistics), in FP32 to rounding and in bf16 to bf16's
// precision; and the predictor gives the same grasps through either.
#include "orange/detail_onednn.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "orange/detail_model.h"
#include "orange/precision.h"
#include "orange/predictor.h"
#include "testutil/error_of.h"

namespace orangesim::orange {
namespace {

double maxDifference(const internal::HeadOutputs& a, const internal::HeadOutputs& b) {
  double worst = 0;
  const torch::Tensor* as[] = {&a.quality, &a.cos,          &a.sin,
                               &a.width,   &a.graspability, &a.orientation};
  const torch::Tensor* bs[] = {&b.quality, &b.cos,          &b.sin,
                               &b.width,   &b.graspability, &b.orientation};
  for (int i = 0; i < 6; ++i) {
    if (!as[i]->defined()) continue;
    worst = std::max(worst, (*as[i] - *bs[i]).abs().max().item<double>());
  }
  return worst;
}

void expectPlanMatches(const NetworkSpec& spec, int size) {
  torch::manual_seed(5);
  auto net = internal::makeNetwork(spec);
  {
    torch::NoGradGuard no_grad;
    for (auto& b : net->named_buffers()) {  // batch norm statistics other than 0 and 1
      if (b.key().find("running_mean") != std::string::npos) b.value().uniform_(-0.2, 0.2);
      if (b.key().find("running_var") != std::string::npos) b.value().uniform_(0.5, 2.0);
    }
  }
  net->eval();
  const torch::Tensor x = torch::rand({1, 1, size, size}) * 2 - 1;
  torch::NoGradGuard no_grad;
  const internal::HeadOutputs reference = net->forward(x);
  const double scale = reference.quality.abs().max().item<double>();
  internal::OneDnnPlan fp32(*net, spec, size, false);
  EXPECT_LT(maxDifference(fp32.forward(x), reference), 1e-4 * std::max(1.0, scale));
  if (cpuRunsBf16()) {  // an AVX2-only CPU has no bf16 convolution in oneDNN
    internal::OneDnnPlan bf16(*net, spec, size, true);
    EXPECT_LT(maxDifference(bf16.forward(x), reference), 0.03 * std::max(1.0, scale));
  }
  EXPECT_THAT(testing::errorOf([&] {
                fp32.forward(torch::zeros({1, 1, size / 2, size / 2}));
              }),
              ::testing::HasSubstr("built for one"));
}

TEST(OneDnnPlan, GgCnn2MatchesTheNetwork) {
  expectPlanMatches({Backbone::kGgCnn2, Heads::kOrange, 3, 16}, 64);
  expectPlanMatches({Backbone::kGgCnn2, Heads::kGgCnn, 1, 16}, 32);
}

TEST(OneDnnPlan, UNetMatchesTheNetwork) {
  expectPlanMatches({Backbone::kUNet, Heads::kOrange, 3, 8}, 64);
}

TEST(OneDnnPlan, PredictorGivesTheSameGraspsEitherWay) {
  torch::manual_seed(2);
  ModelCard card;
  card.network = {Backbone::kGgCnn2, Heads::kOrange, 3, 16};
  card.input_size = 96;
  const Model model(card);
  cv::Mat depth(200, 200, CV_32F, cv::Scalar(1.0f));
  depth(cv::Rect(80, 70, 40, 25)).setTo(0.95f);
  const Prediction a = Predictor(model, 2, Precision::kFloat32, Backend::kOneDnn).predict(depth);
  const Prediction b = Predictor(model, 2, Precision::kFloat32, Backend::kTorch).predict(depth);
  ASSERT_EQ(a.per_bin.size(), b.per_bin.size());
  for (std::size_t i = 0; i < a.per_bin.size(); ++i) {
    EXPECT_NEAR(a.per_bin[i].score, b.per_bin[i].score, 1e-5);
    EXPECT_NEAR(a.per_bin[i].rect.center.row, b.per_bin[i].rect.center.row, 1e-9);
    EXPECT_NEAR(a.per_bin[i].rect.angle, b.per_bin[i].rect.angle, 1e-4);
  }
  EXPECT_THAT(testing::errorOf([&] { Predictor(model, 0, Precision::kBFloat16, Backend::kTorch); }),
              ::testing::HasSubstr("FP32 only"));
}

}  // namespace
}  // namespace orangesim::orange
