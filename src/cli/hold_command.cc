// cli: `orangesim hold SCENARIO.yaml` — one scripted hold of an object by the free-floating
// gripper or hand, or by the whole robot's left gripper; prints the judge's record as JSON.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/log.h"
#include "scenario/hold_file.h"
#include "scenario/records.h"
#include "scene/robot_model.h"
#include "trial/variants.h"

namespace orangesim::cli {
namespace {

struct HoldArgs {
  std::vector<std::string> scenarios;
  std::string root = defaultProjectRoot();
  double friction = -1;
  double perturb = 0;
  bool trace = false;
  std::string variants = "results/variants";
  OverrideFlags sets;
};

void runRobotHold(const Config& c, const HoldArgs& a) {
  if (a.perturb > 0)
    throw Error(c.origin() + ": --perturb moves free-floating grasps; the robot's grasp is fixed");
  trial::RobotHoldScenario s = scenario::parseRobotHoldScenario(c, a.root);
  if (a.friction >= 0) s.object_friction = a.friction;
  nlohmann::json j =
      scenario::toJson(trial::runRobotGripperHold(s, scene::RobotModel(a.root), a.root));
  j["scenario"] = s.name;
  j["effector"] = "robot_gripper";
  std::cout << j.dump() << std::endl;
}

void runHoldCommand(const HoldArgs& a) {
  for (const std::string& path : a.scenarios) {
    const Config c = Config::load(path).withOverrides(a.sets.overrides());
    if (scenario::isRobotHoldScenario(c)) {
      runRobotHold(c, a);
      continue;
    }
    trial::HoldScenario s = scenario::parseHoldScenario(c, a.root);
    if (a.friction >= 0) s.object_friction = a.friction;
    s.trace = a.trace;
    trial::useVariants(s, a.root, a.variants);
    const std::vector<Pose> grasps =
        a.perturb > 0 ? trial::perturbedGrasps(s.grasp, a.perturb) : std::vector<Pose>{s.grasp};
    int held = 0;
    for (const Pose& grasp : grasps) {
      trial::HoldScenario variant = s;
      variant.grasp = grasp;
      const trial::HoldRecord r = trial::runHold(variant, a.root);
      held += r.held;
      nlohmann::json j = scenario::toJson(r);
      j["scenario"] = s.name;
      j["effector"] = scene::toString(s.effector);
      if (!s.effector_variant.empty()) j["effector_urdf"] = s.effector_variant;
      if (!s.object_variant.empty()) j["object_urdf"] = s.object_variant;
      const Eigen::Vector3d offset = grasp.translation() - s.grasp.translation();
      if (a.perturb > 0) j["grasp_offset_m"] = {offset.x(), offset.y(), offset.z()};
      std::cout << j.dump() << std::endl;
    }
    if (a.perturb > 0)
      log().info("{}: held {} of {} grasps within {} m", s.name, held, grasps.size(), a.perturb);
  }
}

}  // namespace

void addHoldCommand(CLI::App& app) {
  auto args = std::make_shared<HoldArgs>();
  CLI::App* sub = app.add_subcommand("hold",
                                     "Scripted hold: close an end effector on an object, lift it "
                                     "and judge a 10 s hold (JSON out)");
  sub->add_option("scenarios", args->scenarios,
                  "hold scenario YAML files (experiments/hold/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--root", args->root, "project folder holding robots/ and objects/")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  sub->add_option("--friction", args->friction,
                  "override the object's lateral friction coefficient")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--perturb", args->perturb,
                  "also run the grasp moved this far (m) along +-x, +-y, +-z: 7 holds, robustness")
      ->check(CLI::Range(0.0, 0.05));
  sub->add_flag("--trace", args->trace, "log each phase: object displacement and what touches it");
  sub->add_option("--variants", args->variants,
                  "folder for the URDFs that a morphology or an object scale make")
      ->capture_default_str();
  args->sets.add(*sub);
  sub->callback([args] { runHoldCommand(*args); });
}

}  // namespace orangesim::cli
