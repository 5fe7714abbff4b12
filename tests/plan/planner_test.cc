// OMPL planning of an arm's motion: around an obstacle on a collision-free path within limits,
// with reasons when it cannot, the same path for the same seed, a timing within the velocity
// limits, and a trajectory that the joint controllers follow in Bullet to its goal.
#include "plan/planner.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "plan/robot_fixture.h"
#include "sim/body.h"
#include "sim/joint_controller.h"

namespace orangesim::plan {
namespace {

using fixture::leftArm;
using fixture::robotUrdf;

JointVector current(const sim::Body& robot, const KinematicChain& chain) {
  JointVector q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = robot.jointPosition(chain.joints()[std::size_t(i)].name);
  return q;
}

// A robot, and a box where the gripper passes halfway along the straight line from the start
// pose to a free goal, so that the planner must go around it.
struct Blocked {
  sim::World world;
  sim::Body* robot = nullptr;
  KinematicChain chain = leftArm();
  JointVector start, goal;

  Blocked() {
    robot = &world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
    start = current(*robot, chain);
    Rng rng = streamRng(21, 0);
    for (int attempt = 0; attempt < 200; ++attempt) {
      JointVector q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i)
        q[i] = uniform(rng, chain.joints()[std::size_t(i)].lower,
                       chain.joints()[std::size_t(i)].upper);
      const Eigen::Vector3d middle = chain.forward((start + q) / 2).translation();
      const Eigen::Vector3d end = chain.forward(q).translation();
      // A goal in front of the robot, the box well away from both ends.
      if (end.x() < 0.4 || (middle - end).norm() < 0.15 ||
          (middle - chain.forward(start).translation()).norm() < 0.15)
        continue;
      sim::World trial;
      trial.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
      trial.addStaticBox("box", Eigen::Vector3d(0.06, 0.06, 0.06),
                         Pose(Eigen::Translation3d(middle)));
      const CollisionChecker checker(trial, "tiago");
      if (!checker.isFree(chain, q) || !checker.isFree(chain, start) ||
          segmentIsFree(chain, checker, start, q, 0.02))
        continue;
      goal = q;
      world.addStaticBox("box", Eigen::Vector3d(0.06, 0.06, 0.06),
                         Pose(Eigen::Translation3d(middle)));
      return;
    }
  }
};

TEST(Planner, GoesAroundAnObstacleOnAFreePathWithinLimits) {
  Blocked b;
  ASSERT_EQ(b.goal.size(), b.chain.dof()) << "no blocked goal found";
  const CollisionChecker checker(b.world, "tiago");
  const PlanResult r = planMotion(b.chain, checker, b.start, b.goal);
  ASSERT_TRUE(r.solved()) << toString(r.status) << ": " << r.detail;
  ASSERT_GE(r.path.size(), 3u);  // the straight line is blocked
  EXPECT_EQ(r.path.front(), b.start);
  EXPECT_EQ(r.path.back(), b.goal);
  for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
    EXPECT_TRUE(b.chain.withinLimits(r.path[k]));
    Collision why;
    // Re-checked four times finer than it was planned.
    EXPECT_TRUE(segmentIsFree(b.chain, checker, r.path[k], r.path[k + 1], 0.005, &why))
        << why.a << " / " << why.b;
  }
  EXPECT_LT(r.seconds, 1.0);
}

TEST(Planner, TheSameSeedGivesTheSamePath) {
  Blocked b;
  ASSERT_EQ(b.goal.size(), b.chain.dof());
  const CollisionChecker checker(b.world, "tiago");
  const PlanResult first = planMotion(b.chain, checker, b.start, b.goal);
  const PlanResult again = planMotion(b.chain, checker, b.start, b.goal);
  ASSERT_TRUE(first.solved());
  ASSERT_EQ(first.path.size(), again.path.size());
  for (std::size_t k = 0; k < first.path.size(); ++k) EXPECT_EQ(first.path[k], again.path[k]);
}

TEST(Planner, SaysWhyItCannot) {
  Blocked b;
  ASSERT_EQ(b.goal.size(), b.chain.dof());
  const CollisionChecker checker(b.world, "tiago");
  JointVector beyond = b.goal;
  beyond[0] = 0.5;  // the torso lifts 0.35 m at most
  PlanResult r = planMotion(b.chain, checker, b.start, beyond);
  EXPECT_EQ(r.status, PlanStatus::kGoalOutOfLimits);
  EXPECT_NE(r.detail.find("torso_lift_joint"), std::string::npos) << r.detail;
  r = planMotion(b.chain, checker, beyond, b.goal);
  EXPECT_EQ(r.status, PlanStatus::kStartOutOfLimits);
  // Halfway along the straight line the gripper is in the box.
  r = planMotion(b.chain, checker, b.start, (b.start + b.goal) / 2);
  EXPECT_EQ(r.status, PlanStatus::kGoalInCollision);
  EXPECT_NE(r.detail.find("box"), std::string::npos) << r.detail;
  PlanOptions hurried;
  hurried.time_limit = 1e-9;
  r = planMotion(b.chain, checker, b.start, b.goal, hurried);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  hurried.planner = "astar";
  EXPECT_THROW(planMotion(b.chain, checker, b.start, b.goal, hurried), Error);
}

TEST(Trajectory, KeepsToTheVelocityLimitsAndTheControllersFollowIt) {
  Blocked b;
  ASSERT_EQ(b.goal.size(), b.chain.dof());
  const CollisionChecker checker(b.world, "tiago");
  const PlanResult r = planMotion(b.chain, checker, b.start, b.goal);
  ASSERT_TRUE(r.solved());
  const Trajectory t = timePath(b.chain, r.path, 0.5);
  ASSERT_EQ(t.points.size(), r.path.size());
  for (std::size_t k = 1; k < t.points.size(); ++k)
    for (int i = 0; i < b.chain.dof(); ++i) {
      const double speed =
          std::abs(t.points[k][i] - t.points[k - 1][i]) / (t.times[k] - t.times[k - 1]);
      EXPECT_LE(speed, 0.5 * b.chain.joints()[std::size_t(i)].velocity + 1e-9);
    }
  EXPECT_EQ(t.at(-1), b.start);
  EXPECT_EQ(t.at(t.duration() + 1), b.goal);

  std::vector<std::string> joints;
  for (const ChainJoint& j : b.chain.joints()) joints.push_back(j.name);
  sim::JointPositionController arm(b.world, *b.robot, joints);
  const double dt = b.world.settings().time_step;
  for (double time = 0; time < t.duration() + 1.0; time += dt) {
    const JointVector q = t.at(time);
    for (int i = 0; i < b.chain.dof(); ++i) arm.setTarget(joints[std::size_t(i)], q[i]);
    b.world.step();
  }
  const JointVector reached = current(*b.robot, b.chain);
  EXPECT_LT((reached - b.goal).cwiseAbs().maxCoeff(), 0.01)
      << "reached " << reached.transpose() << "\ngoal    " << b.goal.transpose();
}

}  // namespace
}  // namespace orangesim::plan
