// The solver's reuse of responses: contact rows built from a link's six unit-wrench responses
// equal the rows Bullet builds one by one, and what a configuration snapshot ignores (translations
// from a fixed base) leaves them unchanged.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <random>

#include "sim/detail_configuration.h"
#include "sim/detail_link_responses.h"
#include "sim/urdf_loader.h"
#include "sim/world.h"

namespace orangesim::sim {
namespace {

using internal::ConfigurationSnapshot;
using internal::LinkResponses;

const std::string kRobot = std::string(ORANGESIM_SOURCE_DIR) + "/robots/tiago_dual/tiago_dual.urdf";

// The robot without gravity, arms bent, stepped once so that Bullet's articulated inertias exist.
struct Robot {
  World world{[] {
    WorldSettings s;
    s.gravity.setZero();
    return s;
  }()};
  Body& body = world.addBody(loadUrdf(kRobot), Pose::Identity(), true, "tiago");
  btMultiBody& mb = *body.multibody();
  Robot() {
    body.resetJoint("torso_lift_joint", 0.2);
    body.resetJoint("arm_left_2_joint", 0.4);
    body.resetJoint("arm_left_4_joint", 1.1);
    world.step();
  }
};

// J and M^-1 J^T of a force `force` at `point` plus a torque `torque`, as Bullet builds a row.
struct Row {
  std::vector<btScalar> jacobian, response;
};
Row bulletRow(btMultiBody& mb, int link, const btVector3& point, const btVector3& torque,
              const btVector3& force) {
  Row r;
  const std::size_t n = std::size_t(mb.getNumDofs() + 6);
  r.jacobian.resize(n);
  r.response.resize(n);
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  mb.fillConstraintJacobianMultiDof(link, point, torque, force, r.jacobian.data(), scratch_r,
                                    scratch_v, scratch_m);
  mb.calcAccelerationDeltasMultiDof(r.jacobian.data(), r.response.data(), scratch_r, scratch_v);
  return r;
}
Row basisRow(const LinkResponses::Basis& b, const btVector3& origin, const btVector3& point,
             const btVector3& torque, const btVector3& force) {
  const btVector3 t = torque + (point - origin).cross(force);
  const btScalar w[6] = {t.x(), t.y(), t.z(), force.x(), force.y(), force.z()};
  Row r;
  const std::size_t n = std::size_t(b.size);
  r.jacobian.assign(n, 0);
  r.response.assign(n, 0);
  for (std::size_t k = 0; k < 6; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      r.jacobian[i] += w[k] * b.jacobian[k * n + i];
      r.response[i] += w[k] * b.response[k * n + i];
    }
  }
  return r;
}
// Largest difference relative to the largest entry.
double relativeDifference(const std::vector<btScalar>& a, const std::vector<btScalar>& b) {
  double diff = 0, scale = 1e-12;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(double(a[i]) - double(b[i])));
    scale = std::max(scale, std::abs(double(a[i])));
  }
  return diff / scale;
}
btVector3 origin(const btMultiBody& mb, int link) {
  return mb.getLink(link).m_cachedWorldTransform.getOrigin();
}

TEST(LinkResponses, RowsEqualBulletsRowByRow) {
  Robot robot;
  const int finger = robot.body.linkIndex("gripper_left_finger_link");
  LinkResponses responses;
  const LinkResponses::Basis& basis = responses.basis(robot.mb, finger);
  ASSERT_EQ(basis.size, robot.mb.getNumDofs() + 6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  const btVector3 o = origin(robot.mb, finger);
  for (int trial = 0; trial < 20; ++trial) {
    const btVector3 point = o + 0.05f * btVector3(u(rng), u(rng), u(rng));
    const btVector3 dir = btVector3(u(rng), u(rng), u(rng)).normalized();
    const btVector3 zero(0, 0, 0);
    // A contact or friction row (a force at the point), then a spinning or rolling row (a torque).
    for (bool torsional : {false, true}) {
      const btVector3 torque = torsional ? dir : zero, force = torsional ? zero : dir;
      const Row direct = bulletRow(robot.mb, finger, point, torque, force);
      const Row combined = basisRow(basis, o, point, torque, force);
      EXPECT_LT(relativeDifference(direct.jacobian, combined.jacobian), 1e-4) << trial;
      EXPECT_LT(relativeDifference(direct.response, combined.response), 1e-3) << trial;
    }
  }
}

TEST(ConfigurationSnapshot, IgnoresTheTorsoLiftButNotTheArm) {
  Robot robot;
  ConfigurationSnapshot snapshot;
  EXPECT_FALSE(snapshot.unchanged(robot.mb, 1e-5));  // nothing taken yet
  snapshot.take(robot.mb);
  EXPECT_TRUE(snapshot.unchanged(robot.mb, 1e-5));
  EXPECT_FALSE(snapshot.unchanged(robot.mb, 0));   // 0: never reuse
  robot.body.resetJoint("torso_lift_joint", 0.3);  // a prismatic joint on the fixed base
  EXPECT_TRUE(snapshot.unchanged(robot.mb, 1e-5));
  robot.body.resetJoint("arm_left_3_joint", 1e-4);
  EXPECT_FALSE(snapshot.unchanged(robot.mb, 1e-5));
  EXPECT_TRUE(snapshot.unchanged(robot.mb, 1e-3));
}

// The entries of a fixed base's six DoFs, which never move and take no impulse.
std::vector<btScalar> jointEntries(const std::vector<btScalar>& rows, int size) {
  std::vector<btScalar> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (int(i % std::size_t(size)) >= 6) out.push_back(rows[i]);
  }
  return out;
}

// What the snapshot ignores must not change the responses: after the torso rose 10 cm, the
// finger's basis computed afresh equals the one from before (its unit wrenches act at the
// finger's origin, which rose with it).
TEST(LinkResponses, TorsoLiftLeavesTheFingerBasisUnchanged) {
  Robot robot;
  const int finger = robot.body.linkIndex("gripper_left_finger_link");
  LinkResponses cache, fresh;
  cache.setReuseTolerance(1e-5);
  const LinkResponses::Basis low = cache.basis(robot.mb, finger);
  const btVector3 low_origin = origin(robot.mb, finger);
  robot.body.resetJoint("torso_lift_joint", 0.3);
  EXPECT_EQ(cache.basis(robot.mb, finger).response, low.response);  // kept over the lift
  robot.world.step();
  EXPECT_NEAR(double(origin(robot.mb, finger).z() - low_origin.z()), 0.1, 1e-4);
  const LinkResponses::Basis& high = fresh.basis(robot.mb, finger);
  EXPECT_LT(relativeDifference(jointEntries(low.jacobian, low.size),
                               jointEntries(high.jacobian, high.size)),
            1e-4);
  EXPECT_LT(relativeDifference(jointEntries(low.response, low.size),
                               jointEntries(high.response, high.size)),
            1e-3);
}

TEST(ConfigurationSnapshot, CountsAFreeBodysPose) {
  World world;
  Body& box = world.addBody(
      loadUrdf(std::string(ORANGESIM_SOURCE_DIR) + "/objects/003_cracker_box/003_cracker_box.urdf"),
      Pose::Identity(), false, "box");
  ConfigurationSnapshot snapshot;
  snapshot.take(*box.multibody());
  EXPECT_TRUE(snapshot.unchanged(*box.multibody(), 1e-5));
  box.multibody()->setBasePos(btVector3(0, 0, 1e-3));
  EXPECT_FALSE(snapshot.unchanged(*box.multibody(), 1e-5));
}

}  // namespace
}  // namespace orangesim::sim
