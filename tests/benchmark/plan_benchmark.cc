// Planning to reachable grasp-like goals, as a trial plans: the robot at its table, a goal pose
// of the gripper 5-25 cm above the table top within the arm's reach (from a random collision-free
// configuration, so it is reachable), inverse kinematics from the home posture (up to 4 distinct
// collision-free solutions), then an OMPL plan to the first one that can be planned to. Counters:
// success rate, median and 95th-percentile wall time of IK plus planning (ms), and of collision
// checks alone (us). Run: scripts/bench.sh plan (docs/RESULTS.md records the figures).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "core/rng.h"
#include "plan/planner.h"
#include "scene/robot_scene.h"
#include "sim/body.h"

namespace orangesim {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;
constexpr double kTableHeight = 0.72;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

void BM_PlanToReachableGoals(benchmark::State& state) {
  // The start: the home posture (torso up, arms beside the body).
  const scene::RobotModel model(kRoot);
  const auto built =
      sim::SceneModel(scene::robotAtTable(model, kTableHeight, model.homePosture())).build();
  sim::World& world = *built;
  const sim::Body& robot = world.body(scene::robot::kBody);
  const plan::KinematicChain& chain = model.armChain(scene::Effector::kGripper);
  Rng rng = streamRng(3, 0);
  auto randomQ = [&] {
    plan::JointVector q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      q[i] =
          uniform(rng, chain.joints()[std::size_t(i)].lower, chain.joints()[std::size_t(i)].upper);
    return q;
  };
  const plan::CollisionChecker checker(world, "robot");
  plan::JointVector start(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    start[i] = robot.jointPosition(chain.joints()[std::size_t(i)].name);
  // The goals: tool poses of random free configurations over the table.
  std::vector<Pose> goals;
  while (goals.size() < std::size_t(state.range(0))) {
    const plan::JointVector q = randomQ();
    const Pose tool = chain.forward(q);
    const Eigen::Vector3d p = tool.translation();
    if (p.x() < 0.45 || p.x() > 0.75 || std::abs(p.y()) > 0.4 || p.z() < kTableHeight + 0.05 ||
        p.z() > kTableHeight + 0.25 || !checker.isFree(chain, q))
      continue;
    goals.push_back(tool);
  }
  std::vector<double> ms, check_us;
  int solved = 0, attempts = 0;
  for (auto _ : state) {
    for (const Pose& goal : goals) {
      const auto t0 = std::chrono::steady_clock::now();
      plan::IkOptions ik_options;
      ik_options.accept = [&](const plan::JointVector& q) { return checker.isFree(chain, q); };
      const plan::IkResult ik = plan::solveIk(chain, goal, start, ik_options);
      bool ok = false;
      for (const plan::JointVector& q : ik.solutions) {
        ok = plan::planMotion(chain, checker, start, q).solved();
        if (ok) break;
      }
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      solved += ok;
      ++attempts;
    }
    for (int k = 0; k < 200; ++k) {
      const plan::JointVector q = randomQ();
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(checker.isFree(chain, q));
      check_us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  state.counters["success"] = double(solved) / std::max(1, attempts);
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p95_ms"] = percentile(ms, 0.95);
  state.counters["check_median_us"] = percentile(check_us, 0.5);
}
BENCHMARK(BM_PlanToReachableGoals)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace orangesim

BENCHMARK_MAIN();
