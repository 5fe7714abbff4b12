#include "sweep/detail_prepared.h"

#include <set>

#include <fmt/format.h>

#include "core/config.h"
#include "core/error.h"
#include "scenario/experiment_file.h"
#include "scenario/hold_file.h"
#include "trial/variants.h"

namespace orangesim::sweep::internal {

using scene::Effector;

namespace {

std::string pointError(const Sweep& s, const SweepPoint& p, const std::exception& e) {
  return fmt::format("{}: point {} ({}): {}", s.path, p.index, describe(p), e.what());
}

}  // namespace

PreparedSweep prepare(const Sweep& s, const std::string& root) {
  PreparedSweep out;
  for (const SweepPoint& p : s.points) {
    try {
      if (s.kind == SweepKind::kRobot) {
        const scenario::RobotExperiment e =
            scenario::loadRobotExperiment(s.experiment, root, p.overrides);
        if (out.cases.empty())
          for (Effector arm : e.arms)
            for (const std::string& object : e.objects) out.cases.emplace_back(object, arm);
        out.robot.push_back(e.scenarios);
        out.morphology.push_back(e.morphology);
        out.objects = e.objects;
      } else {
        std::vector<trial::HoldScenario> point;
        for (const std::string& file : s.holds) {
          const Config c = Config::load(file).withOverrides(p.overrides);
          if (scenario::isRobotHoldScenario(c))
            throw Error(file + ": a hold sweep runs free-effector holds, not the robot's");
          point.push_back(scenario::parseHoldScenario(c, root));
          if (out.cases.size() < s.holds.size())
            out.cases.emplace_back(point.back().name, point.back().effector);
        }
        out.holds.push_back(std::move(point));
      }
    } catch (const Error& e) {
      throw Error(pointError(s, p, e));
    }
  }
  std::set<std::string> names;
  for (const auto& [name, arm] : out.cases)
    if (!names.insert(name + "/" + scene::armName(arm)).second)
      throw Error(s.path + ": two hold files are both named '" + name + "'; name them apart");
  return out;
}

std::vector<SweepTrial> allTrials(const Sweep& s, const PreparedSweep& prepared) {
  std::vector<SweepTrial> out;
  for (const SweepPoint& p : s.points)
    for (const auto& [name, arm] : prepared.cases)
      for (int k = 0; k < s.trials; ++k) out.push_back({p.index, name, arm, k});
  return out;
}

std::vector<std::shared_ptr<const scene::RobotModel>> writeVariants(PreparedSweep& p,
                                                                    const std::string& root,
                                                                    const std::string& dir) {
  std::vector<std::shared_ptr<const scene::RobotModel>> robots;
  // Points of equal morphology (equal values make equal URDFs) share one model.
  std::map<std::string, std::shared_ptr<const scene::RobotModel>> by_morphology;
  for (std::size_t i = 0; i < p.robot.size(); ++i) {
    auto& robot = by_morphology[p.morphology[i].isDefault() ? "" : p.morphology[i].describe()];
    if (!robot) robot = trial::robotVariant(p.morphology[i], root, dir);
    robots.push_back(robot);
    for (auto& [arm, sc] : p.robot[i]) trial::useObjectVariants(sc, p.objects, root, dir);
  }
  for (auto& point : p.holds)
    for (trial::HoldScenario& sc : point) trial::useVariants(sc, root, dir);
  return robots;
}

}  // namespace orangesim::sweep::internal
