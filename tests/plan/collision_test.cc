// Collision checking on a snapshot of the world: the robot's own pose is free, obstacles and
// self-contacts are named, allowed contacts pass, the margin keeps clearance, and the links are
// where Bullet puts them.
#include "plan/collision.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "plan/robot_fixture.h"
#include "sim/body.h"

namespace orangesim::plan {
namespace {

using fixture::leftArm;
using fixture::randomWithinLimits;
using fixture::robotUrdf;

// The gripper's grasping point in the robot's start pose.
Eigen::Vector3d graspPointAtStart() {
  sim::World world;
  const sim::Body& robot = world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  return robot.linkPose("gripper_grasping_frame").translation();
}

TEST(CollisionChecker, TheStartPoseIsFreeAndItsSelfContactsAreListed) {
  sim::World world;
  world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  const CollisionChecker checker(world, "tiago");
  Collision why;
  EXPECT_TRUE(checker.isFree(&why)) << why.a << " / " << why.b;
  // At the zero posture the stretched arms' wrist links overlap (arm 5 and arm 7 are one link
  // apart); the shoulders, 1.5 cm clear of the torso with the lift down, are not listed.
  EXPECT_FALSE(checker.snapshotContacts().empty());
  bool wrist = false;
  for (const Collision& c : checker.snapshotContacts()) {
    EXPECT_LT(c.distance, CollisionOptions{}.margin) << c.a << " / " << c.b;
    EXPECT_FALSE(c.a.rfind("torso", 0) == 0 && c.b.find("_1_link") != std::string::npos)
        << c.a << " / " << c.b;
    wrist |= c.a == "arm_left_5_link" && c.b == "arm_left_7_link";
  }
  EXPECT_TRUE(wrist) << "the left wrist's links overlap in the start pose";
}

TEST(CollisionChecker, LinksAreWhereBulletPutsThem) {
  sim::World world;
  sim::Body& robot = world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  const CollisionChecker checker(world, "tiago");
  const KinematicChain chain = leftArm();
  Rng rng = streamRng(5, 0);
  for (int trial = 0; trial < 5; ++trial) {
    JointVector q = randomWithinLimits(chain, rng);
    for (int i = 0; i < chain.dof(); ++i) {
      q[i] = double(float(q[i]));  // Bullet stores floats
      robot.resetJoint(chain.joints()[std::size_t(i)].name, q[i]);
    }
    const std::vector<Pose> ours = checker.linkPoses(chain, q);
    for (std::size_t k = 0; k < ours.size(); ++k)
      EXPECT_LT((ours[k].translation() - robot.linkPose(int(k) - 1).translation()).norm(), 1e-5)
          << checker.linkNames()[k];
  }
}

TEST(CollisionChecker, FindsSelfCollisionsOfNonAdjacentLinks) {
  sim::World world;
  world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  const CollisionChecker checker(world, "tiago");
  const KinematicChain chain = leftArm();
  Rng rng = streamRng(9, 0);
  int self = 0, free = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Collision why;
    if (checker.isFree(chain, randomWithinLimits(chain, rng), &why)) {
      ++free;
      continue;
    }
    ASSERT_NE(why.a, why.b);
    // Only the robot is in this world: every collision is with itself.
    EXPECT_NE(why.a.find("_link"), std::string::npos) << why.a;
    EXPECT_NE(why.b.find("_link"), std::string::npos) << why.b;
    EXPECT_LT(why.distance, 0.01);
    ++self;
  }
  // Random joint values fold the arm into the body often, but not always.
  EXPECT_GT(self, 10);
  EXPECT_GT(free, 10);
}

TEST(CollisionChecker, AnObstacleIsNamedAndAnAllowedContactPasses) {
  sim::World world;
  world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
  world.addStaticBox("box", Eigen::Vector3d(0.06, 0.06, 0.06),
                     poseAt(0, 0, 0) * Eigen::Translation3d(graspPointAtStart()));
  CollisionChecker checker(world, "tiago");
  Collision why;
  ASSERT_FALSE(checker.isFree(&why));
  EXPECT_EQ(why.b, "box");
  // Allow each link the box touches, one by one (the fingers and the gripper's body).
  std::vector<std::string> allowed;
  while (!checker.isFree(&why) && allowed.size() < 10) {
    ASSERT_EQ(why.b, "box");
    checker.allowContact(why.a, "box");
    allowed.push_back(why.a);
  }
  EXPECT_TRUE(checker.isFree());
  EXPECT_LE(allowed.size(), 5u);
  checker.allowContact(allowed.front(), "box", false);
  EXPECT_FALSE(checker.isFree());
}

// A box moved toward the hand in 2 mm steps: first reported within the 2 cm margin, it is free
// with no margin and a collision with 2 cm.
TEST(CollisionChecker, TheMarginKeepsClearance) {
  const Eigen::Vector3d grasp = graspPointAtStart();
  for (double gap = 0.30; gap > 0; gap -= 0.002) {
    sim::World world;
    world.addBody(robotUrdf(), Pose::Identity(), true, "tiago");
    world.addStaticBox("box", Eigen::Vector3d(0.05, 0.05, 0.05),
                       Pose(Eigen::Translation3d(grasp + Eigen::Vector3d(gap, 0, 0))));
    CollisionOptions wide;
    wide.margin = 0.02;
    Collision why;
    if (CollisionChecker(world, "tiago", wide).isFree(&why)) continue;
    EXPECT_EQ(why.b, "box");
    EXPECT_GT(why.distance, 0.0);
    CollisionOptions none;
    none.margin = 0;
    EXPECT_TRUE(CollisionChecker(world, "tiago", none).isFree());
    return;
  }
  FAIL() << "the box never came within the margin";
}

}  // namespace
}  // namespace orangesim::plan
