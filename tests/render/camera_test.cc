// The pinhole model alone (no GL): intrinsics, projection and deprojection, GL's matrices.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"

namespace orangesim::render {
namespace {

Pose lookingAlongX() {
  // Optical z along world +x, optical x along world -y, optical y along world -z.
  Eigen::Matrix3d r;
  r.col(0) = -Eigen::Vector3d::UnitY();
  r.col(1) = -Eigen::Vector3d::UnitZ();
  r.col(2) = Eigen::Vector3d::UnitX();
  Pose p = Pose::Identity();
  p.translate(Eigen::Vector3d(0.1, 0.2, 1.3));
  p.rotate(r);
  return p;
}

TEST(CameraIntrinsics, AstraHasRobotMdsFocalLength) {
  const CameraIntrinsics k = astraIntrinsics();
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_NEAR(k.fx, 522, 1.0);  // ROBOT.md: fx about 522 px
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 320);
}

TEST(CameraIntrinsics, BadNumbersAreErrors) {
  EXPECT_THROW(CameraIntrinsics::fromFieldOfView(0, 480, 1.0), Error);
  EXPECT_THROW(CameraIntrinsics::fromFieldOfView(640, 480, 0.0), Error);
  EXPECT_THROW(CameraIntrinsics::fromFieldOfView(640, 480, 4.0), Error);
  EXPECT_THROW(CameraIntrinsics::fromFieldOfView(640, 480, 1.0, 1.0, 0.5), Error);
  CameraIntrinsics k = astraIntrinsics();
  k.fx = std::nan("");
  EXPECT_THROW(Camera(k, Pose::Identity()), Error);
}

TEST(Camera, ProjectAndDeprojectRoundTrip) {
  const Camera camera(astraIntrinsics(), lookingAlongX());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 640), v(0, 480), d(0.3, 8);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = camera.deproject(u(rng), v(rng), d(rng));
    const Eigen::Vector3d back = camera.project(p);
    EXPECT_LT((camera.deproject(back.x(), back.y(), back.z()) - p).norm(), 1e-6);
  }
  // The optical axis hits the principal point; a point 1 m ahead and 0.1 m to the camera's
  // right lands fx * 0.1 pixels right of it.
  const Eigen::Vector3d ahead = camera.project(Eigen::Vector3d(1.1, 0.2, 1.3));
  EXPECT_NEAR(ahead.x(), 320, 1e-9);
  EXPECT_NEAR(ahead.y(), 240, 1e-9);
  EXPECT_NEAR(ahead.z(), 1.0, 1e-12);
  const Eigen::Vector3d right = camera.project(Eigen::Vector3d(1.1, 0.1, 1.3));
  EXPECT_NEAR(right.x(), 320 + 0.1 * camera.intrinsics().fx, 1e-9);
}

TEST(Camera, GlMatricesPutPointsWhereProjectDoes) {
  const Camera camera(astraIntrinsics(), lookingAlongX());
  const Eigen::Matrix4d pv = (camera.glProjection() * camera.glView()).cast<double>();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(2.0, 0.5, 1.0), Eigen::Vector3d(0.9, -0.1, 1.6),
                                   Eigen::Vector3d(6.0, 1.0, 0.2)}) {
    const Eigen::Vector4d clip = pv * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    const Eigen::Vector3d expected = camera.project(p);
    EXPECT_NEAR((ndc.x() + 1) / 2 * 640, expected.x(), 1e-3);
    EXPECT_NEAR(480 - (ndc.y() + 1) / 2 * 480, expected.y(), 1e-3);  // GL's rows go up
    EXPECT_NEAR(camera.depthFromWindow((ndc.z() + 1) / 2), expected.z(), 1e-4 * expected.z());
  }
  EXPECT_EQ(camera.depthFromWindow(1.0), 0.0);  // the cleared far plane: nothing there
}

TEST(Camera, LookAtPointsTheOpticalAxisAtTheTarget) {
  const Eigen::Vector3d from(0.1, 0.2, 1.3);
  const Pose along_x = lookAt(from, from + Eigen::Vector3d(2, 0, 0));
  EXPECT_TRUE(along_x.isApprox(lookingAlongX(), 1e-12));
  const Eigen::Vector3d target(0.7, -0.2, 0.75);
  const Camera camera(astraIntrinsics(), lookAt({0.2, 0.1, 1.4}, target));
  const Eigen::Vector3d p = camera.project(target);
  EXPECT_NEAR(p.x(), 320, 1e-9);
  EXPECT_NEAR(p.y(), 240, 1e-9);
  // Looking down at the table, "up" in the image is away from the camera: a point further along
  // the view (beyond the target) lands higher in the image.
  EXPECT_LT(camera.project(target + Eigen::Vector3d(0.5, -0.3, 0)).y(), 240);
  const Pose down = lookAt({0, 0, 2}, {0, 0, 0});
  EXPECT_TRUE(down.linear().col(1).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_THROW(lookAt(target, target), Error);
}

}  // namespace
}  // namespace orangesim::render
