// Map building and decoding speed at S = 320 with about 50 rectangles per image (the figure
// docs/RESULTS.md records). Run: build/tests/maps_benchmark (or scripts/bench.sh).
#include <benchmark/benchmark.h>

#include "core/rng.h"
#include "grasp/decode.h"
#include "grasp/maps.h"
#include "grasp/metric.h"

namespace orangesim::grasp {
namespace {

// 50 rectangles in map pixels: ten grasps at five jaw sizes each, as Jacquard annotates.
std::vector<GraspRect> fiftyRectangles(std::uint64_t seed) {
  Rng rng = streamRng(seed, 0);
  std::vector<GraspRect> rects;
  for (int g = 0; g < 10; ++g) {
    const GraspRect base{{uniform(rng, 60, 260), uniform(rng, 60, 260)},
                         uniform(rng, -kPi / 2, kPi / 2),
                         uniform(rng, 20, 90),
                         0};
    for (double jaw : {3.0, 6.0, 9.0, 12.0, 18.0}) {
      GraspRect r = base;
      r.jaw = jaw;
      rects.push_back(r);
    }
  }
  return rects;
}

void BM_OrangeBuild(benchmark::State& state) {
  MapBuilder builder(MapOptions{});
  OrangeMaps maps;
  const auto rects = fiftyRectangles(1);
  for (auto _ : state) {
    builder.buildOrange(rects, maps);
    benchmark::DoNotOptimize(maps.quality[0].data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OrangeBuild)->Unit(benchmark::kMicrosecond);

void BM_OrangeDecode(benchmark::State& state) {
  MapBuilder builder(MapOptions{});
  OrangeMaps maps;
  builder.buildOrange(fiftyRectangles(1), maps);
  for (auto _ : state) benchmark::DoNotOptimize(decodeOrange(maps));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OrangeDecode)->Unit(benchmark::kMicrosecond);

void BM_GgcnnBuild(benchmark::State& state) {
  MapBuilder builder(MapOptions{});
  GgcnnMaps maps;
  const auto rects = fiftyRectangles(1);
  for (auto _ : state) {
    builder.buildGgcnn(rects, maps);
    benchmark::DoNotOptimize(maps.quality.data);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GgcnnBuild)->Unit(benchmark::kMicrosecond);

void BM_GgcnnDecode(benchmark::State& state) {
  MapBuilder builder(MapOptions{});
  GgcnnMaps maps;
  builder.buildGgcnn(fiftyRectangles(1), maps);
  for (auto _ : state) benchmark::DoNotOptimize(decodeGgcnn(maps, GgcnnDecodeOptions{}));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GgcnnDecode)->Unit(benchmark::kMicrosecond);

// One image of the reconstruction experiment: both representations built, decoded and scored.
void BM_ReconstructImage(benchmark::State& state) {
  MapBuilder builder(MapOptions{});
  OrangeMaps om;
  GgcnnMaps gm;
  const auto rects = fiftyRectangles(1);
  for (auto _ : state) {
    builder.buildOrange(rects, om);
    const auto d = decodeOrange(om);
    benchmark::DoNotOptimize(bestMatch(d.best.rect, rects));
    builder.buildGgcnn(rects, gm);
    if (const auto g = decodeGgcnn(gm, GgcnnDecodeOptions{}))
      benchmark::DoNotOptimize(bestMatch(g->rect, rects));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ReconstructImage)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace orangesim::grasp

BENCHMARK_MAIN();
