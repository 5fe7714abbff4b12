// Per-arm feasibility: a grasp over the table in front of an arm has a pre-grasp, a free straight
// approach and lift, and a plan from home, deterministic for a seed; one far beyond reach says
// no_ik.
#include "trial/feasibility.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/robot_scene.h"
#include "sim/scene.h"

namespace orangesim::trial {
namespace {

using scene::Effector;

struct RobotAtTable {
  scene::RobotModel robot{ORANGESIM_SOURCE_DIR};
  std::unique_ptr<sim::World> world =
      sim::SceneModel(scene::robotAtTable(robot, 0.72, robot.homePosture())).build();

  plan::JointVector home(Effector arm) const {
    const plan::KinematicChain& chain = robot.armChain(arm);
    plan::JointVector q(chain.dof());
    for (int k = 0; k < chain.dof(); ++k)
      q[k] = world->body(scene::robot::kBody).jointPosition(chain.joints()[std::size_t(k)].name);
    return q;
  }
};

// The gripper pointing straight down, closing along world y, at (x, y, z).
Pose downAt(double x, double y, double z) {
  Pose p = poseAt(x, y, z);
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitZ();
  r.col(1) = Eigen::Vector3d::UnitY();
  r.col(2) = r.col(0).cross(r.col(1));
  p.linear() = r;
  return p;
}

TEST(Feasibility, AGraspOverTheTableIsFeasibleWithAMotion) {
  const RobotAtTable s;
  plan::CollisionChecker checker(*s.world, scene::robot::kBody);
  ArmMotion motion;
  const ArmFeasibility f = checkFeasibility(
      s.robot, Effector::kGripper, downAt(0.6, 0.2, 0.82), defaultGraspSettings(Effector::kGripper),
      ReachSettings{}, checker, s.home(Effector::kGripper), 7, &motion);
  ASSERT_TRUE(f.feasible) << f.why_not;
  EXPECT_TRUE(f.why_not.empty());
  EXPECT_GE(motion.to_pregrasp.size(), 2u);
  EXPECT_GE(motion.approach.size(), 2u);
  EXPECT_GE(motion.lift.size(), 2u);
  EXPECT_GT(motion.approach_length, 0.1);
  // The planned path starts at home and the approach ends at the grasp.
  EXPECT_TRUE(motion.to_pregrasp.front().isApprox(s.home(Effector::kGripper)));
  const Pose at = s.robot.armChain(Effector::kGripper).forward(motion.approach.back());
  EXPECT_LT((at.translation() - Eigen::Vector3d(0.6, 0.2, 0.82)).norm(), 2e-3);
  // The same seed, the same motion.
  ArmMotion again;
  checkFeasibility(s.robot, Effector::kGripper, downAt(0.6, 0.2, 0.82),
                   defaultGraspSettings(Effector::kGripper), ReachSettings{}, checker,
                   s.home(Effector::kGripper), 7, &again);
  EXPECT_EQ(again.to_pregrasp.size(), motion.to_pregrasp.size());
  EXPECT_TRUE(again.to_pregrasp.back().isApprox(motion.to_pregrasp.back()));
}

TEST(Feasibility, AGraspBeyondReachIsNoIk) {
  const RobotAtTable s;
  plan::CollisionChecker checker(*s.world, scene::robot::kBody);
  for (Effector arm : {Effector::kGripper, Effector::kHand}) {
    const ArmFeasibility f =
        checkFeasibility(s.robot, arm, downAt(1.6, 0.0, 0.8), defaultGraspSettings(arm),
                         ReachSettings{}, checker, s.home(arm), 7, nullptr);
    EXPECT_FALSE(f.feasible);
    EXPECT_THAT(f.why_not, ::testing::HasSubstr("no_ik")) << scene::armName(arm);
    EXPECT_GT(f.plan_seconds, 0);
  }
}

}  // namespace
}  // namespace orangesim::trial
