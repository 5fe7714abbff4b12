// The networks' speed on the CPU (Debian's libtorch 1.13, tcmalloc): a forward pass of one 320 x
// 320 depth image and a batch-8 training step (forward, ORANGE loss, backward, Adam), for GG-CNN2
// and the CPU-sized U-Net, at 1 and 2 threads (the argument). Run: scripts/bench.sh orange.
#include <benchmark/benchmark.h>

#include "orange/detail_loss.h"
#include "orange/detail_networks.h"

namespace orangesim::orange {
namespace {

constexpr int kSize = 320;

NetworkSpec spec(Backbone b) { return {b, Heads::kOrange, 3, 16}; }

void forward(benchmark::State& state, Backbone backbone) {
  torch::set_num_threads(int(state.range(0)));
  auto net = internal::makeNetwork(spec(backbone));
  net->eval();
  const torch::Tensor x = torch::randn({1, 1, kSize, kSize});
  c10::InferenceMode inference;
  net->forward(x);  // first-call setup
  for (auto _ : state) benchmark::DoNotOptimize(net->forward(x).quality);
}

void trainingStep(benchmark::State& state, Backbone backbone) {
  torch::set_num_threads(int(state.range(0)));
  auto net = internal::makeNetwork(spec(backbone));
  torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(0.002));
  const torch::Tensor x = torch::randn({8, 1, kSize, kSize});
  internal::Targets t;
  for (torch::Tensor* p : {&t.quality, &t.cos, &t.sin, &t.width, &t.occupancy})
    *p = torch::rand({8, 3, kSize, kSize});
  t.graspability = torch::rand({8, 1, kSize, kSize});
  for (auto _ : state) {
    adam.zero_grad();
    const internal::LossTerms loss = internal::orangeLoss(net->forward(x), t, {});
    loss.total.backward();
    adam.step();
  }
}

void BM_GgCnn2Forward(benchmark::State& s) { forward(s, Backbone::kGgCnn2); }
void BM_GgCnn2TrainingStep(benchmark::State& s) { trainingStep(s, Backbone::kGgCnn2); }
void BM_UNet16Forward(benchmark::State& s) { forward(s, Backbone::kUNet); }
void BM_UNet16TrainingStep(benchmark::State& s) { trainingStep(s, Backbone::kUNet); }
BENCHMARK(BM_GgCnn2Forward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GgCnn2TrainingStep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5);
BENCHMARK(BM_UNet16Forward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_UNet16TrainingStep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace orangesim::orange

BENCHMARK_MAIN();
