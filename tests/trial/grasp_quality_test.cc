#include "trial/grasp_quality.h"

#include <cmath>

#include <gtest/gtest.h>

namespace orangesim::trial {
namespace {

// Six contacts at the centres of a 10 cm cube's faces, pushing inwards.
std::vector<QualityContact> cubeFaces(double friction) {
  std::vector<QualityContact> out;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {1.0, -1.0}) {
      QualityContact c;
      c.position = Eigen::Vector3d::Zero();
      c.position[axis] = 0.05 * side;
      c.normal = -c.position.normalized();
      c.friction = friction;
      out.push_back(c);
    }
  return out;
}

TEST(GraspQuality, TheUnitCrossPolytopeHasTheTextbookEpsilonAndVolume) {
  // The hull of +-e_i in six dimensions: facets at 1/sqrt(6) from the origin, volume 2^6 / 6!.
  std::vector<Wrench> w;
  for (int i = 0; i < 6; ++i)
    for (double s : {1.0, -1.0}) w.push_back(s * Wrench::Unit(i));
  const GraspQuality q = wrenchHullQuality(w);
  EXPECT_NEAR(q.epsilon, 1 / std::sqrt(6.0), 1e-9);
  EXPECT_NEAR(q.volume, 64.0 / 720.0, 1e-9);
}

TEST(GraspQuality, FourFrictionlessContactsOnASquareHaveEpsilonZero) {
  // The four sides of a square in the plane z = 0, pushing inwards: no force along z, no torque
  // about x or y; the wrenches span three dimensions.
  std::vector<QualityContact> c;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.05, 0, 0), Eigen::Vector3d(-0.05, 0, 0),
                                   Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0, -0.05, 0)})
    c.push_back({p, -p.normalized(), 0.0});
  const GraspQuality q = graspQuality(c, Eigen::Vector3d::Zero());
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_EQ(q.volume, 0.0);
  EXPECT_EQ(q.contacts, 4);
}

TEST(GraspQuality, FrictionTurnsTheCubesFaceContactsIntoForceClosureAndMoreIsBetter) {
  // Frictionless, every force passes through the centre: no torque can be resisted.
  EXPECT_EQ(graspQuality(cubeFaces(0.0), Eigen::Vector3d::Zero()).epsilon, 0.0);
  const GraspQuality low = graspQuality(cubeFaces(0.2), Eigen::Vector3d::Zero());
  const GraspQuality high = graspQuality(cubeFaces(0.8), Eigen::Vector3d::Zero());
  EXPECT_GT(low.epsilon, 0.0);
  EXPECT_GT(high.epsilon, low.epsilon);
  EXPECT_GT(high.volume, low.volume);
  EXPECT_NEAR(low.torque_scale, 0.05, 1e-12);
  // Epsilon does not depend on the object's size: torques are divided by the contacts' reach.
  std::vector<QualityContact> big = cubeFaces(0.2);
  for (QualityContact& c : big) c.position *= 3;
  EXPECT_NEAR(graspQuality(big, Eigen::Vector3d::Zero()).epsilon, low.epsilon, 1e-9);
}

TEST(GraspQuality, ContactsThatCannotPullTheObjectDownAreNoForceClosure) {
  // Three contacts on the bottom face and one on a side: nothing pushes the object down, so the
  // origin lies outside a hull that does span six dimensions.
  std::vector<QualityContact> c;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.03, 0, -0.05), Eigen::Vector3d(-0.03, 0.03, -0.05),
        Eigen::Vector3d(-0.03, -0.03, -0.05)})
    c.push_back({p, Eigen::Vector3d::UnitZ(), 0.5});
  c.push_back({Eigen::Vector3d(0.05, 0, 0), -Eigen::Vector3d::UnitX(), 0.5});
  const GraspQuality q = graspQuality(c, Eigen::Vector3d::Zero());
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_GT(q.volume, 0.0);
  // Contacts whose normals are all alike lie in one hyperplane of wrench space: no volume.
  c.pop_back();
  EXPECT_EQ(graspQuality(c, Eigen::Vector3d::Zero()).volume, 0.0);
}

}  // namespace
}  // namespace orangesim::trial
