// The networks' shapes and sizes: GG-CNN2's 66,676 parameters with its plain heads (ORANGE.md),
// the paper's 14.8 M-parameter U-Net, and the maps each head gives.
#include "orange/detail_networks.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "orange/precision.h"
#include "testutil/error_of.h"

namespace orangesim::orange {
namespace {

using internal::makeNetwork;
using internal::parameterCount;

std::vector<std::int64_t> shape(const torch::Tensor& t) { return t.sizes().vec(); }

TEST(Networks, GgCnn2WithPlainHeadsHasTheReferenceParameterCount) {
  auto net = makeNetwork({Backbone::kGgCnn2, Heads::kGgCnn, 1, 16});
  EXPECT_EQ(parameterCount(*net), 66676);
  torch::NoGradGuard no_grad;
  const auto out = net->forward(torch::zeros({2, 1, 320, 320}));
  for (const auto* t : {&out.quality, &out.cos, &out.sin, &out.width})
    EXPECT_EQ(shape(*t), (std::vector<std::int64_t>{2, 1, 320, 320}));
  EXPECT_FALSE(out.graspability.defined());
  EXPECT_FALSE(out.orientation.defined());
}

TEST(Networks, OrangeHeadsGiveFiveMapsPerBinAndGraspability) {
  for (int bins : {3, 6}) {
    auto net = makeNetwork({Backbone::kGgCnn2, Heads::kOrange, bins, 16});
    // The backbone's 66,608 plus (5N + 1) 1x1 heads of 16 weights and a bias.
    EXPECT_EQ(parameterCount(*net), 66608 + (5 * bins + 1) * 17);
    torch::NoGradGuard no_grad;
    const auto out = net->forward(torch::zeros({1, 1, 96, 96}));
    for (const auto* t : {&out.quality, &out.cos, &out.sin, &out.width, &out.orientation})
      EXPECT_EQ(shape(*t), (std::vector<std::int64_t>{1, bins, 96, 96}));
    EXPECT_EQ(shape(out.graspability), (std::vector<std::int64_t>{1, 1, 96, 96}));
  }
}

TEST(Networks, UNetHasThePapersSizeAtWidth64) {
  auto paper = makeNetwork({Backbone::kUNet, Heads::kOrange, 3, 64});
  EXPECT_NEAR(double(parameterCount(*paper)), 14.8e6, 0.05e6);  // ORANGE.md: about 14.8 M
  auto small = makeNetwork({Backbone::kUNet, Heads::kOrange, 3, 8});
  torch::NoGradGuard no_grad;
  small->eval();
  const auto out = small->forward(torch::zeros({2, 1, 64, 64}));
  EXPECT_EQ(shape(out.quality), (std::vector<std::int64_t>{2, 3, 64, 64}));
  EXPECT_EQ(shape(out.graspability), (std::vector<std::int64_t>{2, 1, 64, 64}));
}

TEST(Networks, ForwardMultiplyAddsAreTheLayersSums) {
  // ORANGE.md's figure for GG-CNN2 at 320: about 1.5 G multiply-adds (3 GFLOP).
  const NetworkSpec ggcnn2{Backbone::kGgCnn2, Heads::kGgCnn, 1, 16};
  EXPECT_NEAR(ggcnn2.forwardMultiplyAdds(320), 1.5e9, 0.05e9);
  // Halving the side quarters every layer's work.
  EXPECT_DOUBLE_EQ(ggcnn2.forwardMultiplyAdds(160) * 4, ggcnn2.forwardMultiplyAdds(320));
  // The U-Net's work grows as its width squared, but for the first layer and the heads.
  const NetworkSpec unet16{Backbone::kUNet, Heads::kOrange, 3, 16};
  const NetworkSpec unet32{Backbone::kUNet, Heads::kOrange, 3, 32};
  const double ratio = unet32.forwardMultiplyAdds(320) / unet16.forwardMultiplyAdds(320);
  EXPECT_GT(ratio, 3.9);
  EXPECT_LT(ratio, 4.0);
}

// In either layout: channels-last inputs take a phase-major path of their own.
TEST(Networks, SubpixelTransposedConvIsTheTransposedConvolution) {
  torch::manual_seed(3);
  for (int kernel : {3, 2})
    for (bool channels_last : {false, true}) {
      SCOPED_TRACE(channels_last ? "channels last" : "NCHW");
      internal::SubpixelTransposedConv sub(5, 7, kernel);
      torch::Tensor x = torch::randn({2, 5, 6, 8});
      if (channels_last) x = x.contiguous(c10::MemoryFormat::ChannelsLast);
      const int padding = kernel == 3 ? 1 : 0;
      const torch::Tensor reference =
          torch::conv_transpose2d(x, sub->weight, sub->bias, 2, padding, padding);
      const torch::Tensor y = sub->forward(x);
      EXPECT_EQ(shape(y), (std::vector<std::int64_t>{2, 7, 12, 16}));
      EXPECT_EQ(y.is_contiguous(c10::MemoryFormat::ChannelsLast), channels_last);
      EXPECT_LT((y - reference).abs().max().item<float>(), 1e-5) << kernel;
      // The gradients reach the transposed kernel's own parameters.
      const torch::Tensor g = torch::randn_like(y);
      auto grad = [&](const torch::Tensor& out) {
        return torch::autograd::grad({out}, {sub->weight, sub->bias}, {g});
      };
      const auto a = grad(y), b = grad(reference);
      for (int i = 0; i < 2; ++i)
        EXPECT_LT((a[i] - b[i]).abs().max().item<float>(), 1e-4) << kernel;
    }
}

// Channels-last training computes what NCHW does, in value and gradient; bf16 autocast gives
// float maps close to FP32's and float gradients of the float weights.
TEST(Networks, ChannelsLastAndBf16ComputeTheSameNetwork) {
  if (!cpuRunsBf16()) GTEST_SKIP() << "this CPU has no AVX-512: bf16 is not checked on it";
  for (Backbone b : {Backbone::kGgCnn2, Backbone::kUNet}) {
    SCOPED_TRACE(toString(b));
    const NetworkSpec spec{b, Heads::kOrange, 3, 8};
    torch::manual_seed(5);
    auto nchw = makeNetwork(spec);
    auto nhwc = makeNetwork(spec);
    {
      torch::NoGradGuard no_grad;
      auto from = nchw->named_parameters();
      for (auto& p : nhwc->named_parameters()) p.value().copy_(from[p.key()]);
    }
    nhwc->useChannelsLast();
    EXPECT_TRUE(nhwc->named_parameters()["heads.maps.weight"].is_contiguous(
        c10::MemoryFormat::ChannelsLast));
    const torch::Tensor x = torch::randn({2, 1, 64, 64});
    auto run = [&](internal::NetworkImpl& net, Precision precision) {
      net.zero_grad();
      const internal::HeadOutputs out = internal::forwardIn(net, x, precision);
      EXPECT_EQ(out.quality.scalar_type(), torch::kFloat);
      (out.quality.square().sum() + out.orientation.sum()).backward();
      std::map<std::string, torch::Tensor> grads;
      for (auto& p : net.named_parameters()) {
        EXPECT_EQ(p.value().grad().scalar_type(), torch::kFloat) << p.key();
        grads[p.key()] = p.value().grad().clone();
      }
      return std::make_pair(out.quality.detach(), grads);
    };
    const auto [q, g] = run(*nchw, Precision::kFloat32);
    const auto [q_nhwc, g_nhwc] = run(*nhwc, Precision::kFloat32);
    const float scale = q.abs().max().item<float>();
    EXPECT_LT((q - q_nhwc).abs().max().item<float>(), 1e-4 * scale);
    for (const auto& [name, grad] : g) {
      const float grad_scale = grad.abs().max().item<float>() + 1e-12f;
      EXPECT_LT((grad - g_nhwc.at(name)).abs().max().item<float>(), 1e-3 * grad_scale) << name;
    }
    const auto [q_bf16, g_bf16] = run(*nhwc, Precision::kBFloat16);
    EXPECT_LT((q - q_bf16).abs().max().item<float>(), 0.05 * scale);
    const torch::Tensor w = g.at("heads.maps.weight"), w_bf16 = g_bf16.at("heads.maps.weight");
    EXPECT_LT((w - w_bf16).abs().max().item<float>(), 0.05 * w.abs().max().item<float>());
  }
}

TEST(Networks, FastMaxPoolIsMaxPool) {
  const torch::Tensor x = torch::randn({1, 3, 8, 10});
  torch::Tensor fast;
  {
    torch::NoGradGuard no_grad;
    fast = internal::maxPool2(x);
  }
  EXPECT_TRUE(torch::equal(fast, torch::max_pool2d(x, 2)));
  EXPECT_TRUE(torch::equal(internal::maxPool2(x), torch::max_pool2d(x, 2)));
}

TEST(Networks, SpecsAreCheckedAndNamed) {
  EXPECT_THAT(testing::errorOf([] {
                makeNetwork({Backbone::kGgCnn2, Heads::kOrange, 0, 16});
              }),
              ::testing::HasSubstr("at least 1 orientation bin"));
  EXPECT_THAT(testing::errorOf([] {
                makeNetwork({Backbone::kUNet, Heads::kOrange, 3, 0});
              }),
              ::testing::HasSubstr("U-Net width"));
  EXPECT_EQ(parseBackbone("unet"), Backbone::kUNet);
  EXPECT_EQ(toString(parseHeads("ggcnn")), "ggcnn");
  EXPECT_THAT(testing::errorOf([] { parseBackbone("resnet"); }),
              ::testing::HasSubstr("use ggcnn2 or unet"));
  EXPECT_EQ((NetworkSpec{Backbone::kGgCnn2, Heads::kOrange, 3, 16}.outputChannels()), 16);
}

}  // namespace
}  // namespace orangesim::orange
