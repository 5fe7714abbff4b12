#include "trial/feasibility.h"

#include <optional>
#include <vector>

#include <fmt/format.h>

#include "core/clock.h"
#include "core/units.h"
#include "plan/cartesian_path.h"

namespace orangesim::trial {
namespace {

using Clock = std::chrono::steady_clock;

// A pre-grasp whose straight approach and lift are free and reachable.
struct Pregrasp {
  plan::JointVector q;
  std::vector<plan::JointVector> approach, lift;
};

// The poses of one attempt: the TCP at the grasp, the pre-grasp behind it, the lifted TCP.
struct Attempt {
  Pose tcp, pre, lifted;
};

// The checks a converged pre-grasp must pass; sets `rejection` to why it failed one.
class PregraspCheck {
 public:
  // `effector_links`: the checker's links of the arm's end effector.
  PregraspCheck(const plan::KinematicChain& chain, plan::CollisionChecker& checker,
                const std::vector<std::string>& effector_links, const Attempt& at,
                const ReachSettings& reach)
      : chain_(chain), checker_(checker), at_(at), reach_(reach), effector_links_(effector_links) {}

  std::optional<Pregrasp> operator()(const plan::JointVector& q, std::string& rejection) {
    plan::Collision hit;
    if (!checker_.isFree(chain_, q, &hit)) {
      rejection = fmt::format("pregrasp_in_collision: {} touches {}", hit.a, hit.b);
      return std::nullopt;
    }
    auto approach = plan::straightPath(chain_, q, at_.pre, at_.tcp);
    if (!approach) {
      rejection = "approach_unreachable: no straight approach from the pre-grasp";
      return std::nullopt;
    }
    if (!approachIsFree(*approach, hit)) {
      rejection = fmt::format("approach_in_collision: {} touches {}", hit.a, hit.b);
      return std::nullopt;
    }
    auto lift = plan::straightPath(chain_, approach->back(), at_.tcp, at_.lifted);
    if (!lift) {
      rejection = fmt::format("lift_unreachable: the arm cannot lift {:.2f} m", reach_.lift);
      return std::nullopt;
    }
    return Pregrasp{q, std::move(*approach), std::move(*lift)};
  }

 private:
  // The end effector may touch the object and come close to the table on the last stretch (the
  // placement keeps its fingers above the table top).
  bool approachIsFree(const std::vector<plan::JointVector>& path, plan::Collision& hit) {
    for (const std::string& link : effector_links_) {
      checker_.allowContact(link, "object");
      checker_.allowContact(link, "table");
    }
    bool free = true;
    for (std::size_t i = 1; i < path.size() && free; ++i)
      free = plan::segmentIsFree(chain_, checker_, path[i - 1], path[i], reach_.planning.resolution,
                                 &hit);
    for (const std::string& link : effector_links_) {
      checker_.allowContact(link, "object", false);
      checker_.allowContact(link, "table", false);
    }
    return free;
  }

  const plan::KinematicChain& chain_;
  plan::CollisionChecker& checker_;
  const Attempt& at_;
  const ReachSettings& reach_;
  const std::vector<std::string>& effector_links_;
};

// The pre-grasps at one distance and side that pass every check (the IK's restarts go on until
// one does: a solution that fails one is no use to the planner); updates f.why_not when none.
std::vector<Pregrasp> pregrasps(const plan::KinematicChain& chain, PregraspCheck& check,
                                const Attempt& at, const plan::JointVector& home,
                                std::uint64_t ik_seed, ArmFeasibility& f) {
  std::vector<Pregrasp> accepted;
  std::string rejection;  // why the last converged pre-grasp was turned down
  plan::IkOptions ik;
  ik.seed = ik_seed;
  // Reaching a pre-grasp near the head and torso takes many starts: most solutions there put a
  // link into the body.
  ik.restarts = 150;
  // But a pose that no start reaches at all is out of reach. In 20 trials of the robot experiment
  // the first start to converge was the 72nd at the latest (and the first in 99 % of the solves
  // that converged), while 3,177 solves converged in none of their 151 starts.
  ik.give_up_after = 80;
  ik.accept = [&](const plan::JointVector& q) {
    std::optional<Pregrasp> p = check(q, rejection);
    if (p) accepted.push_back(std::move(*p));
    return p.has_value();
  };
  const plan::IkResult pre_ik = plan::solveIk(chain, at.pre, home, ik);
  if (pre_ik.reached()) return accepted;
  if (!rejection.empty())
    f.why_not = rejection;
  else if (f.why_not.rfind("no_ik", 0) == 0)
    f.why_not =
        fmt::format("no_ik: the pre-grasp is {:.0f} mm and {:.0f} deg out of reach",
                    1000 * pre_ik.best_position_error, radiansToDegrees(pre_ik.best_angle_error));
  return {};
}

}  // namespace

ArmFeasibility checkFeasibility(const scene::RobotModel& robot, scene::Effector arm,
                                const Pose& grasp_tcp, const ArmGraspSettings& gs,
                                const ReachSettings& reach, plan::CollisionChecker& checker,
                                const plan::JointVector& home, std::uint64_t seed,
                                ArmMotion* motion) {
  const auto start = Clock::now();
  const plan::KinematicChain& chain = robot.armChain(arm);
  ArmFeasibility f;
  f.why_not = "no_ik: the pre-grasp pose is out of reach or in collision";
  std::vector<std::string> effector_links;
  for (const std::string& link : checker.linkNames())
    if (scene::isEffectorLink(arm, link)) effector_links.push_back(link);
  // The pre-grasp distance ROBOT.md gives, then its minimum: a steep approach from high up puts
  // the full distance out of the arm's reach.
  const Pose sides[2] = {grasp_tcp, flipped(grasp_tcp)};
  for (double distance : {gs.pregrasp, gs.min_pregrasp}) {
    for (int side = 0; side < 2 && !f.feasible; ++side) {
      Attempt at;
      at.tcp = effectorPose(arm, sides[side], gs.palm_shift, gs.thumb_shift);
      at.pre = shifted(at.tcp, -distance * (at.tcp.rotation() * scene::approachAxis(arm)));
      at.lifted = shifted(at.tcp, Eigen::Vector3d(0, 0, reach.lift));
      PregraspCheck check(chain, checker, effector_links, at, reach);
      const std::vector<Pregrasp> accepted =
          pregrasps(chain, check, at, home, seed + std::uint64_t(side), f);
      for (std::size_t k = 0; k < accepted.size() && k < 4 && !f.feasible; ++k) {
        plan::PlanOptions po = reach.planning;
        po.seed = seed;
        const plan::PlanResult plan = plan::planMotion(chain, checker, home, accepted[k].q, po);
        if (!plan.solved()) {
          f.why_not = fmt::format("plan_failed: {} {}", plan::toString(plan.status), plan.detail);
          continue;
        }
        f.feasible = true;
        f.why_not.clear();
        if (motion) *motion = {plan.path, accepted[k].approach, accepted[k].lift, distance};
      }
    }
    if (f.feasible) break;
  }
  f.plan_seconds = secondsSince(start);
  return f;
}

}  // namespace orangesim::trial
