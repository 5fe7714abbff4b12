#include "orange/detail_networks.h"

namespace orangesim::orange::internal {

namespace {

torch::nn::Conv2d conv(int in, int out, int kernel, int padding = 0, int dilation = 1) {
  return torch::nn::Conv2d(
      torch::nn::Conv2dOptions(in, out, kernel).padding(padding).dilation(dilation));
}

// GG-CNN2 (ORANGE.md): 11x11 and 5x5 convolutions, two max-pools, two dilated convolutions and two
// stride-2 transposed convolutions back to full size; ReLU after every layer, Xavier-uniform
// weights as the reference initialises them.
struct GgCnn2Impl : NetworkImpl {
  explicit GgCnn2Impl(const NetworkSpec& spec) {
    encoder = register_module(
        "encoder",
        torch::nn::Sequential(conv(1, 16, 11, 5), torch::nn::ReLU(), conv(16, 16, 5, 2),
                              torch::nn::ReLU(), torch::nn::MaxPool2d(2), conv(16, 16, 5, 2),
                              torch::nn::ReLU(), conv(16, 16, 5, 2), torch::nn::ReLU(),
                              torch::nn::MaxPool2d(2), conv(16, 32, 5, 4, 2), torch::nn::ReLU(),
                              conv(32, 32, 5, 8, 4), torch::nn::ReLU()));
    auto up = [](int in, int out) {
      return torch::nn::ConvTranspose2d(
          torch::nn::ConvTranspose2dOptions(in, out, 3).stride(2).padding(1).output_padding(1));
    };
    decoder = register_module("decoder", torch::nn::Sequential(up(32, 16), torch::nn::ReLU(),
                                                               up(16, 16), torch::nn::ReLU()));
    heads = register_module("heads", HeadLayers(16, spec));
    for (auto& p : named_parameters()) {
      if (p.key().find("weight") != std::string::npos) torch::nn::init::xavier_uniform_(p.value());
    }
  }
  HeadOutputs forward(const torch::Tensor& depth) override {
    return heads->forward(decoder->forward(encoder->forward(depth)));
  }
  torch::nn::Sequential encoder{nullptr}, decoder{nullptr};
  HeadLayers heads{nullptr};
};

// Two 3x3 convolutions, each with batch norm and ReLU.
torch::nn::Sequential doubleConv(int in, int out) {
  auto c = [](int i, int o) {
    return torch::nn::Conv2d(torch::nn::Conv2dOptions(i, o, 3).padding(1).bias(false));
  };
  return torch::nn::Sequential(c(in, out), torch::nn::BatchNorm2d(out), torch::nn::ReLU(),
                               c(out, out), torch::nn::BatchNorm2d(out), torch::nn::ReLU());
}

// U-Net (ORANGE.md): levels w, 2w, 4w, 8w, 8w with 4 max-pools; each way up a 2x2 transposed
// convolution that keeps the channels, the skip concatenated, and a double convolution down to
// the next width (4w, 2w, w, w). w = 64 gives the paper's 14.8 M parameters at N = 3.
struct UNetImpl : NetworkImpl {
  explicit UNetImpl(const NetworkSpec& spec) {
    const int w = spec.unet_width;
    const int widths[5] = {w, 2 * w, 4 * w, 8 * w, 8 * w};
    int in = 1;
    for (int i = 0; i < 5; ++i) {
      down.push_back(register_module("down" + std::to_string(i), doubleConv(in, widths[i])));
      in = widths[i];
    }
    const int outs[4] = {4 * w, 2 * w, w, w};
    for (int i = 0; i < 4; ++i) {
      const int skip = widths[3 - i];
      upsample.push_back(register_module(
          "upsample" + std::to_string(i),
          torch::nn::ConvTranspose2d(torch::nn::ConvTranspose2dOptions(in, in, 2).stride(2))));
      up.push_back(register_module("up" + std::to_string(i), doubleConv(in + skip, outs[i])));
      in = outs[i];
    }
    heads = register_module("heads", HeadLayers(w, spec));
  }
  HeadOutputs forward(const torch::Tensor& depth) override {
    std::vector<torch::Tensor> skips;
    torch::Tensor x = depth;
    for (std::size_t i = 0; i < down.size(); ++i) {
      if (i > 0) x = torch::max_pool2d(x, 2);
      x = down[i]->forward(x);
      skips.push_back(x);
    }
    for (std::size_t i = 0; i < up.size(); ++i) {
      x = upsample[i]->forward(x);
      x = up[i]->forward(torch::cat({x, skips[skips.size() - 2 - i]}, 1));
    }
    return heads->forward(x);
  }
  std::vector<torch::nn::Sequential> down, up;
  std::vector<torch::nn::ConvTranspose2d> upsample;
  HeadLayers heads{nullptr};
};

}  // namespace

HeadLayersImpl::HeadLayersImpl(int features, const NetworkSpec& spec) {
  const int n = spec.heads == Heads::kOrange ? spec.bins : 1;
  quality = register_module("quality", conv(features, n, 1));
  cos = register_module("cos", conv(features, n, 1));
  sin = register_module("sin", conv(features, n, 1));
  width = register_module("width", conv(features, n, 1));
  if (spec.heads == Heads::kOrange) {
    graspability = register_module("graspability", conv(features, 1, 1));
    orientation = register_module("orientation", conv(features, n, 1));
  }
}

HeadOutputs HeadLayersImpl::forward(const torch::Tensor& f) {
  HeadOutputs o{quality->forward(f), cos->forward(f), sin->forward(f), width->forward(f), {}, {}};
  if (graspability) {
    o.graspability = graspability->forward(f);
    o.orientation = orientation->forward(f);
  }
  return o;
}

std::shared_ptr<NetworkImpl> makeNetwork(const NetworkSpec& spec) {
  spec.check();
  if (spec.backbone == Backbone::kGgCnn2) return std::make_shared<GgCnn2Impl>(spec);
  return std::make_shared<UNetImpl>(spec);
}

std::int64_t parameterCount(torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

}  // namespace orangesim::orange::internal
