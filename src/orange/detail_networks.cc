#include "orange/detail_networks.h"

#include <ATen/autocast_mode.h>

#include "core/error.h"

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
        "encoder", torch::nn::Sequential(conv(1, 16, 11, 5), torch::nn::ReLU(), conv(16, 16, 5, 2),
                                         torch::nn::ReLU(), torch::nn::Functional(maxPool2),
                                         conv(16, 16, 5, 2), torch::nn::ReLU(), conv(16, 16, 5, 2),
                                         torch::nn::ReLU(), torch::nn::Functional(maxPool2),
                                         conv(16, 32, 5, 4, 2), torch::nn::ReLU(),
                                         conv(32, 32, 5, 8, 4), torch::nn::ReLU()));
    decoder = register_module(
        "decoder", torch::nn::Sequential(SubpixelTransposedConv(32, 16, 3), torch::nn::ReLU(),
                                         SubpixelTransposedConv(16, 16, 3), torch::nn::ReLU()));
    heads = register_module("heads", HeadLayers(16, spec));
    for (auto& p : named_parameters()) {
      if (p.key().find("weight") != std::string::npos) torch::nn::init::xavier_uniform_(p.value());
    }
  }
  HeadOutputs forward(const torch::Tensor& depth) override {
    return heads->forward(decoder->forward(encoder->forward(inLayout(depth))));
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
      upsample.push_back(
          register_module("upsample" + std::to_string(i), SubpixelTransposedConv(in, in, 2)));
      up.push_back(register_module("up" + std::to_string(i), doubleConv(in + skip, outs[i])));
      in = outs[i];
    }
    heads = register_module("heads", HeadLayers(w, spec));
  }
  HeadOutputs forward(const torch::Tensor& depth) override {
    std::vector<torch::Tensor> skips;
    torch::Tensor x = inLayout(depth);
    for (std::size_t i = 0; i < down.size(); ++i) {
      if (i > 0) x = maxPool2(x);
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
  std::vector<SubpixelTransposedConv> upsample;
  HeadLayers heads{nullptr};
};

}  // namespace

HeadLayersImpl::HeadLayersImpl(int features, const NetworkSpec& spec)
    : bins(spec.heads == Heads::kOrange ? spec.bins : 1), orange(spec.heads == Heads::kOrange) {
  maps = register_module("maps", conv(features, spec.outputChannels(), 1));
}

HeadOutputs HeadLayersImpl::forward(const torch::Tensor& f) {
  NetworkSpec spec;
  spec.heads = orange ? Heads::kOrange : Heads::kGgCnn;
  spec.bins = bins;
  // One conversion of all maps (a no-op for float NCHW) rather than one per map.
  return splitHeads(maps->forward(f).to(torch::kFloat).contiguous(), spec);
}

HeadOutputs splitHeads(const torch::Tensor& all, const NetworkSpec& spec) {
  const int bins = spec.heads == Heads::kOrange ? spec.bins : 1;
  auto map = [&](int index, int channels) { return all.narrow(1, index * bins, channels); };
  HeadOutputs o{map(0, bins), map(1, bins), map(2, bins), map(3, bins), {}, {}};
  if (spec.heads == Heads::kOrange) {
    o.graspability = map(4, 1);
    o.orientation = all.narrow(1, 4 * bins + 1, bins);
  }
  return o;
}

namespace {

// For each of the 2x2 kernel's 16 entries (output phase py, px; input offset dy, dx), the index
// into the flattened 3x3 transposed kernel, or 9 (a zero) where that phase takes no tap. Output row
// 2m reads input row m through kernel row 1; row 2m + 1 reads row m through kernel row 2 and row
// m + 1 through kernel row 0 (y = 2i - 1 + k, from stride 2 and padding 1).
torch::Tensor subpixelTaps() {
  auto tap = [](int phase, int offset) {
    return phase == 0 ? (offset == 0 ? 1 : -1) : 2 - 2 * offset;
  };
  std::vector<std::int64_t> index;
  for (int py = 0; py < 2; ++py)
    for (int px = 0; px < 2; ++px)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const int ky = tap(py, dy), kx = tap(px, dx);
          index.push_back(ky < 0 || kx < 0 ? 9 : 3 * ky + kx);
        }
  return torch::tensor(index, torch::kLong);
}

}  // namespace

SubpixelTransposedConvImpl::SubpixelTransposedConvImpl(int in, int out, int kernel) {
  if (kernel != 2 && kernel != 3)
    throw Error("SubpixelTransposedConv: kernel " + std::to_string(kernel) + " (2 or 3 only)");
  // ConvTranspose2d's default initialisation (GG-CNN2 re-initialises its weights).
  weight = register_parameter("weight", torch::empty({in, out, kernel, kernel}));
  bias = register_parameter("bias", torch::empty({out}));
  torch::nn::init::kaiming_uniform_(weight, std::sqrt(5.0));
  const double bound = 1.0 / std::sqrt(double(out) * kernel * kernel);
  torch::nn::init::uniform_(bias, -bound, bound);
}

torch::Tensor SubpixelTransposedConvImpl::kernel() const {
  const std::int64_t in = weight.size(0), out = weight.size(1);
  if (weight.size(2) == 2) {
    // Kernel 2, stride 2: the output pixel (2m + py, 2n + px) sees only input pixel (m, n)
    // through kernel tap (py, px), a 1x1 convolution per phase.
    return weight.permute({1, 2, 3, 0}).reshape({4 * out, in, 1, 1});
  }
  const torch::Tensor taps = subpixelTaps();  // built per call: a static would be an inference
                                              // tensor if made under InferenceMode
  const torch::Tensor padded_kernel =
      torch::cat({weight.reshape({in, out, 9}), torch::zeros({in, out, 1}, weight.options())}, 2);
  return padded_kernel.index_select(2, taps)
      .view({in, out, 2, 2, 2, 2})
      .permute({1, 2, 3, 0, 4, 5})
      .reshape({4 * out, in, 2, 2});
}

torch::Tensor SubpixelTransposedConvImpl::forward(const torch::Tensor& x) {
  const torch::Tensor padded = weight.size(2) == 2 ? x : torch::constant_pad_nd(x, {0, 1, 0, 1});
  if (!x.is_contiguous(c10::MemoryFormat::ChannelsLast) || x.size(1) == 1)
    return torch::pixel_shuffle(torch::conv2d(padded, kernel(), bias.repeat_interleave(4)), 2);
  // Channels last: phase-major output channels (phase * out + o), so that in NHWC memory the
  // shuffle moves whole runs of 2 * out values, and the gradient comes back channels last too
  // (libtorch's pixel_shuffle backward returns NCHW, which then costs a layout change and a slow
  // mixed-layout ReLU backward at every layer).
  const std::int64_t out = weight.size(1), k = kernel().size(2);
  const torch::Tensor phase_major =
      kernel().reshape({out, 4, -1}).transpose(0, 1).reshape({4 * out, x.size(1), k, k});
  const torch::Tensor y =
      torch::conv2d(padded.contiguous(c10::MemoryFormat::ChannelsLast),
                    phase_major.contiguous(c10::MemoryFormat::ChannelsLast), bias.repeat(4));
  const std::int64_t n = y.size(0), h = y.size(2), w = y.size(3);
  return y
      .permute({0, 2, 3, 1})  // NHWC
      .reshape({n, h, w, 2, 2, out})
      .permute({0, 1, 3, 2, 4, 5})
      .reshape({n, 2 * h, 2 * w, out})
      .permute({0, 3, 1, 2});
}

torch::Tensor maxPool2(const torch::Tensor& x) {
  if (torch::GradMode::is_enabled() || x.size(-1) % 2 || x.size(-2) % 2)
    return torch::max_pool2d(x, 2);
  using torch::indexing::None;
  using torch::indexing::Slice;
  auto corner = [&](int row, int col) {
    return x.index({"...", Slice(row, None, 2), Slice(col, None, 2)});
  };
  return torch::maximum(torch::maximum(corner(0, 0), corner(0, 1)),
                        torch::maximum(corner(1, 0), corner(1, 1)));
}

void NetworkImpl::useChannelsLast() {
  torch::NoGradGuard no_grad;
  for (torch::Tensor& p : parameters())
    if (p.dim() == 4) p.set_data(p.contiguous(c10::MemoryFormat::ChannelsLast));
  channels_last_ = true;
}

torch::Tensor NetworkImpl::inLayout(const torch::Tensor& x) const {
  if (!channels_last_) return x;
  const torch::Tensor nhwc = x.contiguous(c10::MemoryFormat::ChannelsLast);
  if (nhwc.size(1) != 1) return nhwc;
  // One channel: contiguous(ChannelsLast) keeps the NCHW strides (both describe the same memory),
  // from which libtorch infers NCHW; a channel stride of 1 makes it infer NHWC.
  return nhwc.as_strided(nhwc.sizes(), {nhwc.stride(0), 1, nhwc.stride(2), nhwc.stride(3)});
}

std::shared_ptr<NetworkImpl> makeNetwork(const NetworkSpec& spec) {
  spec.check();
  if (spec.backbone == Backbone::kGgCnn2) return std::make_shared<GgCnn2Impl>(spec);
  return std::make_shared<UNetImpl>(spec);
}

HeadOutputs forwardIn(NetworkImpl& network, const torch::Tensor& depth, Precision precision) {
  if (precision == Precision::kFloat32) return network.forward(depth);
  // Autocast is thread-local state; the guard restores it even when forward throws.
  struct Bf16Autocast {
    Bf16Autocast()
        : was_enabled(at::autocast::is_cpu_enabled()), was(at::autocast::get_autocast_cpu_dtype()) {
      at::autocast::set_cpu_enabled(true);
      at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
    }
    ~Bf16Autocast() {
      at::autocast::set_cpu_enabled(was_enabled);
      at::autocast::set_autocast_cpu_dtype(was);
      // The bf16 weight copies are cached per forward pass; the weights change between passes.
      at::autocast::clear_cache();
    }
    bool was_enabled;
    at::ScalarType was;
  } autocast;
  return network.forward(depth);
}

std::int64_t parameterCount(torch::nn::Module& module) {
  std::int64_t n = 0;
  for (const auto& p : module.parameters()) n += p.numel();
  return n;
}

}  // namespace orangesim::orange::internal
