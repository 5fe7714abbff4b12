// The physics defaults are shared/PHYSICS.md's (240 Hz, 50 solver iterations, 1 mm margins,
// friction anchors), and a world runs with the settings it is given.
#include "sim/world_settings.h"

#include <gtest/gtest.h>

#include "sim/world.h"

namespace orangesim::sim {
namespace {

TEST(WorldSettings, DefaultsAreThePhysicsNotes) {
  const WorldSettings s;
  EXPECT_DOUBLE_EQ(s.time_step, 1.0 / 240.0);
  EXPECT_EQ(s.solver_iterations, 50);
  EXPECT_DOUBLE_EQ(s.collision_margin, 0.001);
  EXPECT_TRUE(s.friction_anchors);
  EXPECT_FALSE(s.split_impulse);
  EXPECT_EQ(s.gravity, Eigen::Vector3d(0, 0, -9.81));
}

TEST(WorldSettings, AWorldStepsWithItsSettings) {
  WorldSettings s;
  s.time_step = 0.002;
  World world(s);
  EXPECT_DOUBLE_EQ(world.settings().time_step, 0.002);
  world.stepFor(0.1);
  EXPECT_NEAR(world.time(), 0.1, 1e-9);
}

}  // namespace
}  // namespace orangesim::sim
