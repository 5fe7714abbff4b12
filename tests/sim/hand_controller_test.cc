// The underactuated hand: the tendons curl every joint to its limit on nothing, and the distal
// phalanges wrap after the proximal one stops on an object.
#include "sim/hand_controller.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/units.h"
#include "sim/controller_fixture.h"
#include "sim/joint_controller.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

using fixture::post;
using fixture::project;

TEST(UnderactuatedHand, ClosingOnNothingCurlsEveryJointToItsLimit) {
  WorldSettings s;
  s.time_step = 1.0 / 1000;
  World world(s);
  Body& hand = world.addBody(project("robots/hand/hand.urdf"), Pose::Identity(), true, "hand");
  UnderactuatedHandController drive(world, hand, UnderactuatedHandController::hey5Actuators());
  drive.close();
  world.stepFor(2.0);
  for (const Joint& j : hand.joints()) {
    if (!j.moves()) continue;
    EXPECT_NEAR(hand.jointPosition(j.name), 45 * kPi / 180, 0.03) << j.name;
  }
  drive.open();
  world.stepFor(2.0);
  EXPECT_LT(hand.jointPosition("hand_index_1_joint"), 0.1);
}

TEST(UnderactuatedHand, DistalPhalangesWrapAfterTheProximalOneStops) {
  WorldSettings s;
  s.time_step = 1.0 / 1000;
  World world(s);
  Body& hand = world.addBody(project("robots/hand/hand.urdf"), Pose::Identity(), true, "hand");
  // A vertical bar across all fingers, just above the proximal phalanges.
  world.addBody(post("<cylinder radius='0.012' length='0.2'/>"), poseAt(0.145, 0.024, 0.0), true,
                "bar");
  UnderactuatedHandController drive(world, hand, UnderactuatedHandController::hey5Actuators());
  drive.close();
  double proximal_stop = -1, distal_at_stop = 0;
  while (world.time() < 2.0) {
    world.step();
    const double v = hand.jointVelocity("hand_index_1_joint");
    if (proximal_stop < 0 && world.time() > 0.05 &&
        hand.jointPosition("hand_index_1_joint") > 0.05 && std::abs(v) < 0.01) {
      proximal_stop = world.time();
      distal_at_stop = hand.jointPosition("hand_index_3_joint");
    }
  }
  ASSERT_GT(proximal_stop, 0) << "the proximal phalanx never stopped";
  const double proximal = hand.jointPosition("hand_index_1_joint");
  EXPECT_LT(proximal, 40 * kPi / 180);  // held back by the bar, not at its limit
  EXPECT_GT(hand.jointPosition("hand_index_3_joint") - distal_at_stop,
            5 * kPi / 180);  // kept flexing
  EXPECT_FALSE(world.contacts("hand", "bar").empty());
}

}  // namespace
}  // namespace orangesim::sim
