// Kinematics of the robot's arm chains: forward kinematics against Bullet's own link poses, the
// Jacobian against finite differences, and inverse kinematics that reaches what is reachable and
// says so when a pose is not.
#include "plan/kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "core/units.h"
#include "plan/robot_fixture.h"
#include "sim/world.h"
#include "testutil/error_of.h"

namespace orangesim::plan {
namespace {

using fixture::randomWithinLimits;
using fixture::robotUrdf;

KinematicChain arm(const std::string& side, const std::string& tip) {
  return KinematicChain::fromUrdf(robotUrdf(), "base_footprint",
                                  tip.empty() ? "arm_" + side + "_tool_link" : tip);
}

TEST(KinematicChain, TorsoAndSevenArmJointsWithTheirLimits) {
  const KinematicChain left = arm("left", "");
  ASSERT_EQ(left.dof(), 8);
  EXPECT_EQ(left.joints()[0].name, "torso_lift_joint");
  EXPECT_TRUE(left.joints()[0].prismatic);
  EXPECT_DOUBLE_EQ(left.joints()[0].upper, 0.35);
  EXPECT_EQ(left.joints()[7].name, "arm_left_7_joint");
  EXPECT_NEAR(left.joints()[3].upper, 225 * kPi / 180, 1e-9);  // joint 3: -45 ... 225 deg
}

// Bullet computes in single precision here: poses agree to its rounding, far below 1 um.
TEST(KinematicChain, ForwardKinematicsMatchesBulletsLinkPoses) {
  sim::WorldSettings settings;
  settings.gravity.setZero();
  sim::World world(settings);
  sim::Body& robot = world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  Rng rng = streamRng(7, 0);
  for (const std::string side : {"left", "right"}) {
    for (const std::string& tip :
         {"arm_" + side + "_4_link", "arm_" + side + "_tool_link",
          std::string(side == "left" ? "gripper_grasping_frame" : "hand_link")}) {
      const KinematicChain chain = arm(side, tip);
      for (int trial = 0; trial < 10; ++trial) {
        JointVector q = randomWithinLimits(chain, rng);
        for (int i = 0; i < chain.dof(); ++i) {
          // What Bullet stores (float), so that both sides evaluate the same joint values.
          q[i] = double(float(q[i]));
          robot.resetJoint(chain.joints()[std::size_t(i)].name, q[i]);
        }
        const Pose bullet = robot.linkPose(tip);
        const Pose ours = chain.forward(q);
        EXPECT_LT((bullet.translation() - ours.translation()).norm(), 1e-6) << tip;
        EXPECT_LT(Eigen::AngleAxisd(bullet.linear().transpose() * ours.linear()).angle(), 1e-5)
            << tip;
      }
    }
  }
}

TEST(KinematicChain, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain = arm("right", "hand_link");
  Rng rng = streamRng(3, 0);
  const JointVector q = randomWithinLimits(chain, rng);
  Pose at;
  const Jacobian j = chain.jacobian(q, &at);
  EXPECT_TRUE(at.isApprox(chain.forward(q)));
  const double h = 1e-6;
  for (int i = 0; i < chain.dof(); ++i) {
    JointVector up = q, down = q;
    up[i] += h;
    down[i] -= h;
    const Pose a = chain.forward(up), b = chain.forward(down);
    const Eigen::Vector3d linear = (a.translation() - b.translation()) / (2 * h);
    const Eigen::Vector3d angular = poseError(b, a).tail<3>() / (2 * h);
    EXPECT_LT((j.col(i).head<3>() - linear).norm(), 1e-6) << i;
    EXPECT_LT((j.col(i).tail<3>() - angular).norm(), 1e-6) << i;
  }
}

TEST(InverseKinematics, ReachesAReachablePoseWithDistinctSolutions) {
  const KinematicChain chain = arm("left", "gripper_grasping_frame");
  Rng rng = streamRng(11, 0);
  for (int trial = 0; trial < 5; ++trial) {
    const JointVector truth = randomWithinLimits(chain, rng);
    const Pose target = chain.forward(truth);
    // Start from the middle of the limits, not from the answer.
    const JointVector middle = (chain.lowerLimits() + chain.upperLimits()) / 2;
    const IkResult r = solveIk(chain, target, middle);
    ASSERT_TRUE(r.reached()) << "trial " << trial << ": " << r.best_position_error << " m, "
                             << r.best_angle_error << " rad";
    for (const JointVector& q : r.solutions) {
      EXPECT_TRUE(chain.withinLimits(q));
      const Eigen::Matrix<double, 6, 1> e = poseError(chain.forward(q), target);
      EXPECT_LT(e.head<3>().norm(), 1e-3);
      EXPECT_LT(e.tail<3>().norm(), 0.01);
    }
    // Eight joints for six constraints: a redundant arm has more than one way there.
    EXPECT_GE(r.solutions.size(), 2u) << "trial " << trial;
    for (std::size_t a = 0; a < r.solutions.size(); ++a)
      for (std::size_t b = a + 1; b < r.solutions.size(); ++b)
        EXPECT_GE((r.solutions[a] - r.solutions[b]).cwiseAbs().maxCoeff(), 0.2);
  }
}

// With a check, only solutions it accepts count: here those with the torso lift below 0.1 m.
TEST(InverseKinematics, KeepsOnlyAcceptedSolutions) {
  const KinematicChain chain = arm("left", "gripper_grasping_frame");
  JointVector truth = (chain.lowerLimits() + chain.upperLimits()) / 2;
  truth[0] = 0.05;
  const Pose target = chain.forward(truth);
  IkOptions o;
  o.accept = [](const JointVector& q) { return q[0] < 0.1; };
  const IkResult r = solveIk(chain, target, JointVector::Zero(chain.dof()), o);
  ASSERT_TRUE(r.reached());
  for (const JointVector& q : r.solutions) EXPECT_LT(q[0], 0.1);
  o.accept = [](const JointVector&) { return false; };
  EXPECT_FALSE(solveIk(chain, target, JointVector::Zero(chain.dof()), o).reached());
}

TEST(InverseKinematics, ReportsAnUnreachablePose) {
  const KinematicChain chain = arm("left", "gripper_grasping_frame");
  const Pose far = poseAt(2.5, 0.0, 1.0);  // 2.5 m ahead: the arm is under 1 m long
  IkOptions o;
  o.restarts = 5;
  const IkResult r = solveIk(chain, far, JointVector::Zero(chain.dof()), o);
  EXPECT_FALSE(r.reached());
  EXPECT_GT(r.best_position_error, 1.0);
}

// A target that no start reaches ends the search after give_up_after starts; one that converges
// (but is turned down, so that the restarts go on) runs them all.
TEST(InverseKinematics, GivesUpOnATargetNoStartReaches) {
  const KinematicChain chain = arm("left", "gripper_grasping_frame");
  IkOptions o;
  o.restarts = 40;
  o.give_up_after = 6;
  const IkResult far = solveIk(chain, poseAt(2.5, 0.0, 1.0), JointVector::Zero(chain.dof()), o);
  EXPECT_FALSE(far.reached());
  EXPECT_EQ(far.starts, 6);
  const Pose near = chain.forward((chain.lowerLimits() + chain.upperLimits()) / 2);
  o.accept = [](const JointVector&) { return false; };
  const IkResult refused = solveIk(chain, near, JointVector::Zero(chain.dof()), o);
  EXPECT_FALSE(refused.reached());
  EXPECT_EQ(refused.starts, 41);
  o.give_up_after = 0;
  EXPECT_EQ(solveIk(chain, poseAt(2.5, 0.0, 1.0), JointVector::Zero(chain.dof()), o).starts, 41);
}

TEST(InverseKinematics, TheSameSeedGivesTheSameSolutions) {
  const KinematicChain chain = arm("right", "hand_link");
  const Pose target = chain.forward((chain.lowerLimits() + chain.upperLimits()) / 3);
  const IkResult a = solveIk(chain, target, JointVector::Zero(chain.dof()));
  const IkResult b = solveIk(chain, target, JointVector::Zero(chain.dof()));
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (std::size_t i = 0; i < a.solutions.size(); ++i) EXPECT_EQ(a.solutions[i], b.solutions[i]);
}

TEST(KinematicChain, BadChainsAreNamed) {
  EXPECT_THAT(testing::errorOf([] { arm("left", "no_such_link"); }),
              ::testing::HasSubstr("no link 'no_such_link'"));
  EXPECT_THAT(testing::errorOf([] {
                KinematicChain::fromUrdf(robotUrdf(), "arm_left_4_link", "arm_right_tool_link");
              }),
              ::testing::HasSubstr("does not hang below 'arm_left_4_link'"));
  const KinematicChain chain = arm("left", "");
  EXPECT_THAT(testing::errorOf([&] { chain.forward(JointVector::Zero(3)); }),
              ::testing::HasSubstr("3 joint values for a chain of 8"));
}

}  // namespace
}  // namespace orangesim::plan
