// Conversions at Bullet's edge: vectors and poses round-trip, and a URDF pose means the same
// transform in both worlds.
#include "sim/bullet_convert.h"

#include <gtest/gtest.h>

namespace orangesim::sim::internal {
namespace {

Pose somePose() {
  Pose p = poseAt(0.1, -0.2, 0.3);
  p.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return p;
}

TEST(BulletConvert, VectorsAndPosesRoundTrip) {
  const Eigen::Vector3d v(1.5, -2.25, 3.125);
  EXPECT_EQ(toEigen(toBt(v)), v);
  const Pose p = somePose();
  const Pose back = toEigen(toBt(p));
  EXPECT_TRUE(back.isApprox(p, 1e-6));
  // The same point maps to the same place either way.
  const Eigen::Vector3d x(0.3, 0.2, 0.1);
  EXPECT_TRUE(toEigen(toBt(p) * toBt(x)).isApprox(p * x, 1e-6));
}

TEST(BulletConvert, UrdfPosesAreTheSameTransform) {
  urdf::Pose u;
  u.position = urdf::Vector3(0.1, 0.2, 0.3);
  u.rotation.setFromRPY(0.1, -0.4, 0.9);
  const Pose e = toEigen(u);
  const Eigen::Vector3d x(0.5, -0.1, 0.2);
  EXPECT_TRUE(toEigen(toBt(u) * toBt(x)).isApprox(e * x, 1e-6));
  EXPECT_TRUE(e.translation().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
}

}  // namespace
}  // namespace orangesim::sim::internal
