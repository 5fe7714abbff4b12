// The pose type: a translation made by poseAt, moved by shifted, its rotation left alone.
#include "core/pose.h"

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(Pose, PoseAtIsATranslationAndShiftedMovesInTheWorld) {
  const Pose p = poseAt(1, 2, 3);
  EXPECT_TRUE(p.rotation().isIdentity());
  EXPECT_EQ(p.translation(), Eigen::Vector3d(1, 2, 3));
  Pose turned = p;
  turned.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const Pose moved = shifted(turned, Eigen::Vector3d(0.1, 0, 0));
  // Along world x, not the pose's own x.
  EXPECT_TRUE(moved.translation().isApprox(Eigen::Vector3d(1.1, 2, 3)));
  EXPECT_TRUE(moved.rotation().isApprox(turned.rotation()));
}

}  // namespace
}  // namespace orangesim
