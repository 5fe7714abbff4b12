// Real-time factors of the Bullet world (simulated seconds per wall second, counter "rtf"):
// the 10 s scripted holds, the whole robot at rest with an object, and the whole robot holding
// it, at the default step and at 1 kHz.
// Run: scripts/bench.sh (docs/RESULTS.md records the figures).
#include <benchmark/benchmark.h>

#include "scenario/hold_file.h"
#include "scene/robot_model.h"
#include "sim/gripper_controller.h"
#include "sim/hand_controller.h"
#include "sim/joint_controller.h"
#include "trial/hold.h"
#include "trial/robot_hold.h"

namespace orangesim {
namespace {

const std::string kRoot = ORANGESIM_SOURCE_DIR;

// Times whole hold trials: counter "rtf" is simulated seconds per wall second.
template <typename RunTrial>
void timeHolds(benchmark::State& state, RunTrial run) {
  double simulated = 0;
  bool held = true;
  for (auto _ : state) {
    const trial::HoldRecord r = run();
    simulated += r.sim_time;
    held &= r.held;
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  if (!held) state.SkipWithError("the hold failed");
}

void holdBenchmark(benchmark::State& state, const std::string& name) {
  const trial::HoldScenario s =
      scenario::loadHoldScenario(kRoot + "/experiments/hold/" + name + ".yaml", kRoot);
  timeHolds(state, [&] { return trial::runHold(s, kRoot); });
}

void BM_GripperHoldChipsCan(benchmark::State& state) { holdBenchmark(state, "chips_can_gripper"); }
BENCHMARK(BM_GripperHoldChipsCan)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_HandHoldChipsCan(benchmark::State& state) { holdBenchmark(state, "chips_can_hand"); }
BENCHMARK(BM_HandHoldChipsCan)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

// The robot standing at the table, torso up, with every joint under position control (arms, torso,
// head, gripper and hand drives), the chips can on the table in front of it: 10 s per iteration.
void BM_RobotWithObject(benchmark::State& state) {
  sim::WorldSettings settings;
  settings.time_step = 1.0 / double(state.range(0));
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::World world(settings);
    Pose table = Pose::Identity();
    table.translate(Eigen::Vector3d(0.8, 0, 0.70));
    world.addStaticBox("table", {1.2, 0.8, 0.04}, table);
    sim::Body& robot = world.addBody(sim::loadUrdf(kRoot + "/robots/tiago_dual/tiago_dual.urdf"),
                                     Pose::Identity(), true, "tiago");
    robot.resetJoint("torso_lift_joint",
                     0.35);  // arms (straight out at zero angles) clear the table
    Pose object = Pose::Identity();
    object.translate(Eigen::Vector3d(0.6, 0, 0.721));
    world.addBody(sim::loadUrdf(kRoot + "/objects/001_chips_can/001_chips_can.urdf"), object, false,
                  "object");
    std::vector<std::string> joints{"torso_lift_joint", "head_1_joint", "head_2_joint"};
    for (const char* side : {"left", "right"}) {
      for (int k = 1; k <= 7; ++k)
        joints.push_back(std::string("arm_") + side + "_" + std::to_string(k) + "_joint");
    }
    sim::JointPositionController arms(world, robot, joints);
    sim::ParallelGripperController gripper(world, robot, "gripper_left_finger_joint",
                                           "gripper_right_finger_joint");
    sim::UnderactuatedHandController hand(world, robot,
                                          sim::UnderactuatedHandController::hey5Actuators());
    state.ResumeTiming();
    world.stepFor(10.0);
    simulated += world.time();
  }
  state.counters["rtf"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RobotWithObject)
    ->Arg(240)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

// The whole robot, every joint servoed, closes its left gripper on the chips can, lifts it 0.2 m
// with the torso and holds it 10 s (the judge's hold phase): the whole ~16 s trial.
void BM_RobotGripperHold(benchmark::State& state) {
  trial::RobotHoldScenario s;
  s.physics.time_step = 1.0 / double(state.range(0));
  const scene::RobotModel robot(kRoot);
  timeHolds(state, [&] { return trial::runRobotGripperHold(s, robot, kRoot); });
}
BENCHMARK(BM_RobotGripperHold)
    ->Arg(240)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
}  // namespace orangesim

BENCHMARK_MAIN();
