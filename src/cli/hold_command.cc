// cli: `orangesim hold SCENARIO.yaml` — one scripted hold of an object by the free-floating
// gripper or hand; prints the judge's record as JSON.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/options.h"
#include "core/log.h"
#include "experiment/scenario_io.h"

namespace orangesim::cli {
namespace {

struct HoldArgs {
  std::vector<std::string> scenarios;
  std::string root = defaultProjectRoot();
  double friction = -1;
  bool trace = false;
};

void runHoldCommand(const HoldArgs& a) {
  for (const std::string& path : a.scenarios) {
    experiment::HoldScenario s = experiment::loadHoldScenario(path, a.root);
    if (a.friction >= 0) s.object_friction = a.friction;
    s.trace = a.trace;
    const experiment::HoldRecord r = experiment::runHold(s, a.root);
    nlohmann::json j = experiment::toJson(r);
    j["scenario"] = s.name;
    j["effector"] = experiment::toString(s.effector);
    std::cout << j.dump() << std::endl;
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
  sub->add_flag("--trace", args->trace, "log each phase: object displacement and what touches it");
  sub->callback([args] { runHoldCommand(*args); });
}

}  // namespace orangesim::cli
