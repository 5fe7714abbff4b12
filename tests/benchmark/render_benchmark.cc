// Frames per second of the head camera (counter "fps"): the whole robot, the table and one object
// at 640x480, depth + RGB + segmentation read back, on whatever EGL renders here (llvmpipe on a
// machine without a GPU; it uses every core). Run: scripts/bench.sh render.
#include <benchmark/benchmark.h>

#include "render/depth_camera.h"
#include "scene/robot_view.h"

namespace orangesim {
namespace {

void BM_HeadCameraFrame(benchmark::State& state) {
  const scene::RobotViewScenario scenario;  // the chips can on the table
  const auto world = scene::buildRobotView(scenario, scene::RobotModel(ORANGESIM_SOURCE_DIR),
                                           ORANGESIM_SOURCE_DIR);
  const Pose optical = world->body("robot").linkPose("head_camera_optical_frame");
  render::DepthCamera camera(render::astraIntrinsics());
  camera.capture(*world, optical);  // uploads the meshes once
  for (auto _ : state) benchmark::DoNotOptimize(camera.capture(*world, optical));
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HeadCameraFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace orangesim

BENCHMARK_MAIN();
