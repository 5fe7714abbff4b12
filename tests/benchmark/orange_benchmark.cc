// The networks' speed on the CPU (Debian's libtorch 1.13, tcmalloc, OpenBLAS): a forward pass of
// one 320 x 320 depth image and a batch-8 training step (forward, ORANGE loss, backward, Adam; in
// FP32 or bf16, channels last as the trainer runs it or NCHW as before), for GG-CNN2 and the
// CPU-sized U-Net, at 1 and 2 threads (the argument). Each reports its FLOP rate
// and x_bound, its time over the compute bound: the network's FLOPs (NetworkSpec::
// forwardMultiplyAdds; a training step counts 3x the forward's per image) at the FP32 peak that
// main() measures first. Run: scripts/bench.sh orange.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <chrono>

#include "fp32_peak.h"
#include "orange/detail_loss.h"
#include "orange/detail_networks.h"
#include "orange/detail_onednn.h"

namespace orangesim::orange {
namespace {

constexpr int kSize = 320;
constexpr int kBatch = 8;
double g_peak[3] = {0, 0, 0};  // FLOP/s at 1 and 2 threads

NetworkSpec spec(Backbone b, int unet_width = 16) { return {b, Heads::kOrange, 3, unet_width}; }

// Sets the FLOP rate and the ratio to the compute bound from the loop's own clock.
class BoundCounters {
 public:
  BoundCounters(benchmark::State& state, double flops_per_iteration)
      : state_(state), flops_(flops_per_iteration), start_(std::chrono::steady_clock::now()) {}
  ~BoundCounters() {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() /
        double(state_.iterations());
    const double peak = g_peak[state_.range(0)];
    state_.counters["GFLOP/s"] = flops_ / seconds * 1e-9;
    state_.counters["x_bound"] = seconds / (flops_ / peak);
  }

 private:
  benchmark::State& state_;
  double flops_;
  std::chrono::steady_clock::time_point start_;
};

// libtorch's modules (the reference and the training path).
void forward(benchmark::State& state, Backbone backbone, int width = 16) {
  torch::set_num_threads(int(state.range(0)));
  auto net = internal::makeNetwork(spec(backbone, width));
  net->eval();
  const torch::Tensor x = torch::randn({1, 1, kSize, kSize});
  c10::InferenceMode inference;
  net->forward(x);  // first-call setup
  BoundCounters counters(state, 2 * spec(backbone, width).forwardMultiplyAdds(kSize));
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(x).quality);
}

// The oneDNN plan the predictor runs, FP32 or bf16 (the bound stays the FP32 one).
void planForward(benchmark::State& state, Backbone backbone, bool bf16) {
  torch::set_num_threads(int(state.range(0)));
  auto net = internal::makeNetwork(spec(backbone));
  net->eval();
  internal::OneDnnPlan plan(*net, spec(backbone), kSize, bf16);
  const torch::Tensor x = torch::randn({1, 1, kSize, kSize});
  c10::InferenceMode inference;
  plan.forward(x);  // first-call setup
  BoundCounters counters(state, 2 * spec(backbone).forwardMultiplyAdds(kSize));
  for (auto _ : state) benchmark::DoNotOptimize(plan.forward(x).quality);
}

// As the trainer runs it (channels last), or NCHW as it ran before (the layout alone is worth
// 1.2x in FP32 and 1.7x in bf16).
enum class Layout { kNchw, kChannelsLast };

void trainingStep(benchmark::State& state, Backbone backbone, int width = 16,
                  Precision precision = Precision::kFloat32,
                  Layout layout = Layout::kChannelsLast) {
  torch::set_num_threads(int(state.range(0)));
  auto net = internal::makeNetwork(spec(backbone, width));
  if (layout == Layout::kChannelsLast) net->useChannelsLast();
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(0.002));
  const torch::Tensor x = torch::randn({kBatch, 1, kSize, kSize});
  internal::Targets t;
  for (torch::Tensor* p : {&t.quality, &t.cos, &t.sin, &t.width, &t.occupancy})
    *p = torch::rand({kBatch, 3, kSize, kSize});
  t.graspability = torch::rand({kBatch, 1, kSize, kSize});
  auto step = [&] {
    adam.zero_grad();
    const internal::LossTerms loss =
        internal::orangeLoss(internal::forwardIn(*net, x, precision), t, {});
    loss.total.backward();
    adam.step();
  };
  step();  // first-call setup (oneDNN builds its primitives for each new shape)
  BoundCounters counters(state, 3 * kBatch * 2 * spec(backbone, width).forwardMultiplyAdds(kSize));
  for (auto _ : state) step();
}

// What oneDNN attains on a convolution it runs at its best (64 -> 64 channels, 3x3, 128 x 128):
// the practical ceiling below the FMA peak.
void BM_OneDnnConvolution(benchmark::State& state) {
  torch::set_num_threads(int(state.range(0)));
  const torch::Tensor x = torch::randn({1, 64, 128, 128}), w = torch::randn({64, 64, 3, 3});
  c10::InferenceMode inference;
  BoundCounters counters(state, 2.0 * 128 * 128 * 64 * 64 * 9);
  for (auto _ : state) benchmark::DoNotOptimize(torch::conv2d(x, w, {}, 1, 1));
}

void BM_GgCnn2Forward(benchmark::State& s) { forward(s, Backbone::kGgCnn2); }
void BM_GgCnn2TrainingStepNchw(benchmark::State& s) {
  trainingStep(s, Backbone::kGgCnn2, 16, Precision::kFloat32, Layout::kNchw);
}
void BM_GgCnn2TrainingStep(benchmark::State& s) { trainingStep(s, Backbone::kGgCnn2); }
void BM_GgCnn2TrainingStepBf16(benchmark::State& s) {
  trainingStep(s, Backbone::kGgCnn2, 16, Precision::kBFloat16);
}
void BM_UNet16Forward(benchmark::State& s) { forward(s, Backbone::kUNet); }
void BM_GgCnn2PlanFp32(benchmark::State& s) { planForward(s, Backbone::kGgCnn2, false); }
void BM_GgCnn2PlanBf16(benchmark::State& s) { planForward(s, Backbone::kGgCnn2, true); }
void BM_UNet16PlanFp32(benchmark::State& s) { planForward(s, Backbone::kUNet, false); }
void BM_UNet16PlanBf16(benchmark::State& s) { planForward(s, Backbone::kUNet, true); }
void BM_UNet16TrainingStepNchw(benchmark::State& s) {
  trainingStep(s, Backbone::kUNet, 16, Precision::kFloat32, Layout::kNchw);
}
void BM_UNet16TrainingStep(benchmark::State& s) { trainingStep(s, Backbone::kUNet); }
void BM_UNet16TrainingStepBf16(benchmark::State& s) {
  trainingStep(s, Backbone::kUNet, 16, Precision::kBFloat16);
}
// The U-Net's cost against its base width (the second argument), at 2 threads: what the CPU-sized
// default is chosen by (docs/RESULTS.md).
void BM_UNetWidthForward(benchmark::State& s) { forward(s, Backbone::kUNet, int(s.range(1))); }
void BM_UNetWidthTrainingStep(benchmark::State& s) {
  trainingStep(s, Backbone::kUNet, int(s.range(1)));
}
BENCHMARK(BM_UNetWidthForward)
    ->ArgsProduct({{2}, {8, 16, 32, 64}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_UNetWidthTrainingStep)
    ->ArgsProduct({{2}, {8, 16, 32, 64}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_OneDnnConvolution)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GgCnn2Forward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GgCnn2TrainingStepNchw)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_GgCnn2TrainingStep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_GgCnn2TrainingStepBf16)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_UNet16Forward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GgCnn2PlanFp32)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GgCnn2PlanBf16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UNet16PlanFp32)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UNet16PlanBf16)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UNet16TrainingStepNchw)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_UNet16TrainingStep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);
BENCHMARK(BM_UNet16TrainingStepBf16)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// Which library answers libtorch's sgemm_ calls: Debian's libblas.so.3 alternative is the
// reference BLAS unless OpenBLAS is installed, and that alone made the networks 2-3x slower.
std::string blasLibrary() {
  Dl_info info{};
  void* sgemm = dlsym(RTLD_DEFAULT, "sgemm_");
  return sgemm && dladdr(sgemm, &info) && info.dli_fname ? info.dli_fname : "not found";
}

}  // namespace
}  // namespace orangesim::orange

int main(int argc, char** argv) {
  using orangesim::orange::g_peak;
  for (int threads : {1, 2}) {
    const auto peak = orangesim::bench::measureFp32Peak(threads);
    g_peak[threads] = peak.flops_per_second;
    benchmark::AddCustomContext("fp32_peak_" + std::to_string(threads) + "_threads",
                                std::to_string(int(peak.flops_per_second * 1e-9)) + " GFLOP/s (" +
                                    peak.isa + " FMA chains)");
  }
  benchmark::AddCustomContext("blas", orangesim::orange::blasLibrary());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
