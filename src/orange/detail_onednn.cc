#include "orange/detail_onednn.h"

#include <oneapi/dnnl/dnnl.hpp>

#include <cstring>
#include <functional>
#include <unordered_map>
#include <vector>

#include "core/error.h"

namespace orangesim::orange::internal {

namespace {

using dnnl::memory;
using Tag = memory::format_tag;

// A parameter or buffer of the network by its dotted name, as contiguous FP32.
torch::Tensor tensorNamed(NetworkImpl& network, const std::string& name) {
  for (const auto& p : network.named_parameters())
    if (p.key() == name) return p.value().detach().to(torch::kFloat).contiguous();
  for (const auto& b : network.named_buffers())
    if (b.key() == name) return b.value().detach().to(torch::kFloat).contiguous();
  throw Error("oneDNN plan: the network has no '" + name + "'");
}

}  // namespace

struct OneDnnPlan::Impl {
  dnnl::engine engine{dnnl::engine::kind::cpu, 0};
  dnnl::stream stream{engine};
  memory::data_type type;
  struct Step {
    dnnl::primitive primitive;
    std::unordered_map<int, memory> args;
    std::function<void()> custom;  // instead of a primitive
  };
  std::vector<Step> steps;
  memory input;   // FP32 nchw, its handle set per call
  memory output;  // FP32 nchw, owned
  memory current;
  NetworkSpec spec;
  int size = 0;

  memory::dims dims() const { return current.get_desc().dims(); }

  void add(const dnnl::primitive& primitive, std::unordered_map<int, memory> args) {
    Step step;
    step.primitive = primitive;
    step.args = std::move(args);
    steps.push_back(std::move(step));
  }

  // `m` in layout `want`, through a reorder step when it is not already.
  memory inLayout(const memory& m, const memory::desc& want) {
    if (m.get_desc() == want) return m;
    memory r(want, engine);
    add(dnnl::reorder(m, r), {{DNNL_ARG_FROM, m}, {DNNL_ARG_TO, r}});
    return r;
  }

  // Weights packed once, now: the user's FP32 tensor reordered into the primitive's layout.
  memory packed(const torch::Tensor& t, const memory::dims& d, Tag tag, const memory::desc& want) {
    memory user({d, memory::data_type::f32, tag}, engine, t.data_ptr());
    memory out(want, engine);
    dnnl::reorder(user, out).execute(stream, user, out);
    stream.wait();
    return out;
  }

  memory bias(const torch::Tensor& b) {
    memory m({{b.size(0)}, memory::data_type::f32, Tag::x}, engine);
    std::memcpy(m.get_data_handle(), b.data_ptr(), sizeof(float) * std::size_t(b.numel()));
    return m;
  }

  static dnnl::primitive_attr reluAttr(bool relu) {
    dnnl::primitive_attr attr;
    if (relu) {
      dnnl::post_ops ops;
      ops.append_eltwise(1.0f, dnnl::algorithm::eltwise_relu, 0.0f, 0.0f);
      attr.set_post_ops(ops);
    }
    return attr;
  }

  // weight [out, in, k, k], bias [out]; torch's padding and dilation (padding before and after
  // may differ); `dst_tag` any lets oneDNN choose the output layout.
  void conv(const torch::Tensor& w, const torch::Tensor& b, int pad, int dilation, bool relu,
            int pad_after = -1, Tag dst_tag = Tag::any) {
    if (pad_after < 0) pad_after = pad;
    const memory::dims d = dims();
    const memory::dim out = w.size(0), k = w.size(2);
    const memory::dim extent = dilation * (k - 1) + 1;
    const memory::dims dst{d[0], out, d[2] + pad + pad_after - extent + 1,
                           d[3] + pad + pad_after - extent + 1};
    auto described = [&](Tag tag) {
      const dnnl::convolution_forward::desc desc(
          dnnl::prop_kind::forward_inference, dnnl::algorithm::convolution_direct,
          {d, type, Tag::any}, {{out, w.size(1), k, k}, type, Tag::any},
          {{out}, memory::data_type::f32, Tag::x}, {dst, type, tag}, {1, 1},
          {dilation - 1, dilation - 1}, {pad, pad}, {pad_after, pad_after});
      return dnnl::convolution_forward::primitive_desc(desc, reluAttr(relu), engine);
    };
    dnnl::convolution_forward::primitive_desc pd = described(dst_tag);
    // An output layout that this CPU's kernels cannot write falls to oneDNN's reference code
    // (NHWC phases on AVX2: 40 times slower than the whole network's bound): the kernel writes
    // its own layout then, and a reorder makes the one asked for.
    const bool reorder_after =
        dst_tag != Tag::any && std::string(pd.impl_info_str()).rfind("ref", 0) == 0;
    if (reorder_after) pd = described(Tag::any);
    const memory src = inLayout(current, pd.src_desc());
    const memory weights = packed(w, {out, w.size(1), k, k}, Tag::oihw, pd.weights_desc());
    memory dst_memory(pd.dst_desc(), engine);
    add(dnnl::convolution_forward(pd), {{DNNL_ARG_SRC, src},
                                        {DNNL_ARG_WEIGHTS, weights},
                                        {DNNL_ARG_BIAS, bias(b)},
                                        {DNNL_ARG_DST, dst_memory}});
    current = reorder_after ? inLayout(dst_memory, {dst, type, dst_tag}) : dst_memory;
  }

  // A transposed convolution of stride 2 (weight [in, out, k, k] in torch's layout, bias [out]),
  // as SubpixelTransposedConv computes it: an ordinary convolution to the four output phases,
  // then a pixel shuffle. (oneDNN 2.6's own deconvolution took 9 and 36 ms for GG-CNN2's two.)
  // The phases are made phase-major (channel phase * out + o) and written in NHWC, so that the
  // shuffle moves whole runs of `out` channels.
  void transposedConv(const torch::Tensor& w, const torch::Tensor& b, bool relu) {
    const std::int64_t in = w.size(0), out = w.size(1), k = w.size(2);
    SubpixelTransposedConv sub{static_cast<int>(in), static_cast<int>(out), static_cast<int>(k)};
    sub->weight.copy_(w);
    const torch::Tensor object_major = sub->kernel();  // channel o * 4 + phase
    const std::int64_t kk = object_major.size(2);
    const torch::Tensor phase_major =
        object_major.view({out, 4, in, kk, kk}).transpose(0, 1).reshape({4 * out, in, kk, kk});
    conv(phase_major.contiguous(), b.repeat({4}).contiguous(), 0, 1, relu, k == 3 ? 1 : 0,
         Tag::nhwc);
    const memory phases = current;
    const memory::dims d = dims();
    const memory::dim height = d[2], width = d[3];
    memory shuffled({{1, out, 2 * height, 2 * width}, type, Tag::nhwc}, engine);
    const std::size_t run = std::size_t(out) * memory::data_type_size(type);
    Step step;
    step.custom = [phases, shuffled, height, width, run] {
      const auto* from = static_cast<const char*>(phases.get_data_handle());
      auto* to = static_cast<char*>(shuffled.get_data_handle());
      at::parallel_for(0, height, 1, [&](std::int64_t begin, std::int64_t end) {
        for (std::int64_t h = begin; h < end; ++h)
          for (std::int64_t x = 0; x < width; ++x)
            for (int phase = 0; phase < 4; ++phase) {
              const std::int64_t row = 2 * h + phase / 2, col = 2 * x + phase % 2;
              std::memcpy(to + (row * 2 * width + col) * run,
                          from + ((h * width + x) * 4 + phase) * run, run);
            }
      });
    };
    steps.push_back(step);
    current = shuffled;
  }

  void maxPool() {
    const memory::dims d = dims();
    const dnnl::pooling_forward::desc desc(
        dnnl::prop_kind::forward_inference, dnnl::algorithm::pooling_max, current.get_desc(),
        {{d[0], d[1], d[2] / 2, d[3] / 2}, type, Tag::any}, {2, 2}, {2, 2}, {0, 0}, {0, 0});
    const dnnl::pooling_forward::primitive_desc pd(desc, engine);
    memory dst_memory(pd.dst_desc(), engine);
    add(dnnl::pooling_forward(pd), {{DNNL_ARG_SRC, current}, {DNNL_ARG_DST, dst_memory}});
    current = dst_memory;
  }

  // current = [current, skip] along the channels.
  void concatenate(const memory& skip) {
    const dnnl::concat::primitive_desc pd(1, {current.get_desc(), skip.get_desc()}, engine);
    memory dst_memory(pd.dst_desc(), engine);
    add(dnnl::concat(pd), {{DNNL_ARG_MULTIPLE_SRC, current},
                           {DNNL_ARG_MULTIPLE_SRC + 1, skip},
                           {DNNL_ARG_DST, dst_memory}});
    current = dst_memory;
  }

  void buildGgCnn2(NetworkImpl& net) {
    const int convs[6] = {0, 2, 5, 7, 10, 12}, pads[6] = {5, 2, 2, 2, 4, 8},
              dilations[6] = {1, 1, 1, 1, 2, 4};
    for (int i = 0; i < 6; ++i) {
      const std::string name = "encoder." + std::to_string(convs[i]);
      conv(tensorNamed(net, name + ".weight"), tensorNamed(net, name + ".bias"), pads[i],
           dilations[i], true);
      if (i == 1 || i == 3) maxPool();
    }
    for (const char* name : {"decoder.0", "decoder.2"})
      transposedConv(tensorNamed(net, std::string(name) + ".weight"),
                     tensorNamed(net, std::string(name) + ".bias"), true);
  }

  // Conv (no bias) + batch norm (running statistics) folded into one convolution with bias.
  void convBatchNorm(NetworkImpl& net, const std::string& conv_name, const std::string& bn) {
    const torch::Tensor w = tensorNamed(net, conv_name + ".weight");
    const torch::Tensor gamma = tensorNamed(net, bn + ".weight"),
                        beta = tensorNamed(net, bn + ".bias");
    const torch::Tensor mean = tensorNamed(net, bn + ".running_mean");
    const torch::Tensor var = tensorNamed(net, bn + ".running_var");
    const torch::Tensor scale = gamma / torch::sqrt(var + 1e-5);  // BatchNorm2d's default eps
    conv((w * scale.view({-1, 1, 1, 1})).contiguous(), (beta - mean * scale).contiguous(), 1, 1,
         true);
  }

  void buildUNet(NetworkImpl& net) {
    std::vector<memory> skips;
    for (int i = 0; i < 5; ++i) {
      if (i > 0) maxPool();
      const std::string block = "down" + std::to_string(i);
      convBatchNorm(net, block + ".0", block + ".1");
      convBatchNorm(net, block + ".3", block + ".4");
      skips.push_back(current);
    }
    for (int i = 0; i < 4; ++i) {
      const std::string up = "upsample" + std::to_string(i);
      transposedConv(tensorNamed(net, up + ".weight"), tensorNamed(net, up + ".bias"), false);
      concatenate(skips[skips.size() - 2 - std::size_t(i)]);
      const std::string block = "up" + std::to_string(i);
      convBatchNorm(net, block + ".0", block + ".1");
      convBatchNorm(net, block + ".3", block + ".4");
    }
  }
};

OneDnnPlan::OneDnnPlan(NetworkImpl& network, const NetworkSpec& spec, int size, bool bf16)
    : impl_(std::make_unique<Impl>()) {
  Impl& p = *impl_;
  p.spec = spec;
  p.size = size;
  p.type = bf16 ? memory::data_type::bf16 : memory::data_type::f32;
  torch::NoGradGuard no_grad;
  try {
    p.input = memory({{1, 1, size, size}, memory::data_type::f32, Tag::nchw}, p.engine, nullptr);
    p.current = p.input;
    if (spec.backbone == Backbone::kGgCnn2) {
      p.buildGgCnn2(network);
    } else {
      p.buildUNet(network);
    }
    p.conv(tensorNamed(network, "heads.maps.weight"), tensorNamed(network, "heads.maps.bias"), 0, 1,
           false);
    p.output = memory({{1, spec.outputChannels(), size, size}, memory::data_type::f32, Tag::nchw},
                      p.engine);
    const memory out = p.current;
    p.add(dnnl::reorder(out, p.output), {{DNNL_ARG_FROM, out}, {DNNL_ARG_TO, p.output}});
  } catch (const dnnl::error& e) {
    throw Error(std::string("oneDNN plan: ") + e.what() +
                (bf16 ? " (does this CPU have bf16 support?)" : ""));
  }
}

OneDnnPlan::~OneDnnPlan() = default;

HeadOutputs OneDnnPlan::forward(const torch::Tensor& depth) {
  Impl& p = *impl_;
  const torch::Tensor x = depth.to(torch::kFloat).contiguous();
  if (x.sizes() != torch::IntArrayRef({1, 1, p.size, p.size}))
    throw Error("oneDNN plan: built for one " + std::to_string(p.size) + " px image");
  p.input.set_data_handle(x.data_ptr());
  for (Impl::Step& s : p.steps) {
    if (s.custom) {
      p.stream.wait();
      s.custom();
    } else {
      s.primitive.execute(p.stream, s.args);
    }
  }
  p.stream.wait();
  const torch::Tensor all =
      torch::from_blob(p.output.get_data_handle(), {1, p.spec.outputChannels(), p.size, p.size},
                       torch::kFloat)
          .clone();
  return splitHeads(all, p.spec);
}

}  // namespace orangesim::orange::internal
