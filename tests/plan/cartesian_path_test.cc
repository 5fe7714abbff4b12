// Straight tool lines as joint paths: every waypoint's tool pose lies on the line, one step per
// centimetre, an unreachable line is no path; a path timed evenly spans its duration.
#include "plan/cartesian_path.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "plan/robot_fixture.h"

namespace orangesim::plan {
namespace {

TEST(CartesianPath, EveryWaypointIsOnTheLine) {
  const KinematicChain chain = fixture::leftArm();
  JointVector q = JointVector::Zero(chain.dof());
  q << 0.2, 0.3, 0.4, 0.2, 1.2, 0.1, 0.5, 0.1;
  const Pose from = chain.forward(q);
  const Pose to = shifted(from, Eigen::Vector3d(0, 0, -0.1));  // 10 cm straight down
  const auto path = straightPath(chain, q, from, to);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->size(), 11u);  // the start and ten 1 cm steps
  for (std::size_t i = 0; i < path->size(); ++i) {
    const Pose p = chain.forward((*path)[i]);
    const double s = double(i) / double(path->size() - 1);
    EXPECT_LT((p.translation() - (from.translation() + s * (to.translation() - from.translation())))
                  .norm(),
              1e-3)
        << i;
    EXPECT_LT(Eigen::AngleAxisd(p.rotation().transpose() * from.rotation()).angle(), 1e-2) << i;
  }
}

TEST(CartesianPath, AnUnreachableLineIsNoPath) {
  const KinematicChain chain = fixture::leftArm();
  const JointVector q = JointVector::Zero(chain.dof());
  const Pose from = chain.forward(q);
  EXPECT_FALSE(straightPath(chain, q, from, shifted(from, Eigen::Vector3d(3, 0, 0))).has_value());
}

TEST(CartesianPath, EvenlyTimedSpansItsDuration) {
  const std::vector<JointVector> path(5, JointVector::Zero(8));
  const Trajectory t = evenlyTimed(path, 2.0);
  ASSERT_EQ(t.times.size(), 5u);
  EXPECT_DOUBLE_EQ(t.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.times[2], 1.0);
  EXPECT_DOUBLE_EQ(t.duration(), 2.0);
  EXPECT_EQ(evenlyTimed({JointVector::Zero(8)}, 3.0).times, std::vector<double>{0.0});
}

}  // namespace
}  // namespace orangesim::plan
