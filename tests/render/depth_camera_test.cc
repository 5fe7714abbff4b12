// Rendering a world: metric depth, silhouettes where the pinhole model puts them, segmentation
// ids that name the bodies, and identical frames from identical states. Runs on Mesa's llvmpipe.
#include "render/depth_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/urdf_loader.h"

namespace orangesim::render {
namespace {

// A camera at the world origin (raised by `height`) looking along +x: optical x = world -y,
// optical y = world -z.
Pose cameraAlongX(double height = 0) { return lookAt({0, 0, height}, {1, 0, height}); }

sim::WorldSettings still() {
  sim::WorldSettings s;
  s.gravity.setZero();
  return s;
}

// A fixed body with one sphere (or box) visual; `name` keeps the renderer's mesh caches apart.
sim::UrdfFile shapeUrdf(const std::string& name, const std::string& geometry) {
  return sim::parseUrdf("<robot name='" + name + "'><link name='" + name +
                            "'><inertial><mass value='1'/><inertia ixx='1' iyy='1' izz='1' "
                            "ixy='0' ixz='0' iyz='0'/></inertial><visual><geometry>" +
                            geometry +
                            "</geometry><material name='m'><color rgba='0.2 0.6 0.9 "
                            "1'/></material></visual></link></robot>",
                        "/virtual/" + name + ".urdf");
}

TEST(DepthCamera, PlaneAtOneMetreReadsOneMetreEverywhere) {
  sim::World world(still());
  world.addStaticBox("wall", {0.02, 4, 4}, poseAt(1.01, 0, 0));  // front face at x = 1.000 m
  DepthCamera camera(astraIntrinsics());
  const Frame f = camera.capture(world, cameraAlongX());
  ASSERT_EQ(f.depth.size(), 640u * 480u);
  double worst = 0;
  for (float d : f.depth) worst = std::max(worst, std::abs(double(d) - 1.0));
  EXPECT_LT(worst, 1e-3);
}

TEST(DepthCamera, NothingInViewReadsZeroDepthAndIdZero) {
  sim::World world(still());
  world.addStaticBox("behind", {0.1, 0.1, 0.1}, poseAt(-1, 0, 0));
  world.addStaticBox("too_far", {0.1, 4, 4}, poseAt(9, 0, 0));  // past the 8 m clip
  DepthCamera camera(astraIntrinsics());
  const Frame f = camera.capture(world, cameraAlongX());
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    ASSERT_EQ(f.depth[i], 0.0f);
    ASSERT_EQ(f.ids[i], 0u);
  }
}

TEST(DepthCamera, BoxCornersLandWhereThePinholeModelPutsThem) {
  sim::World world(still());
  Pose box = poseAt(1.5, 0.1, -0.05);
  box.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  box.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d size(0.3, 0.2, 0.25);
  world.addStaticBox("box", size, box);
  DepthCamera depth_camera(astraIntrinsics());
  const Frame f = depth_camera.capture(world, cameraAlongX());
  // The silhouette's extent in pixels against the projected corners' extent.
  int min_u = 640, max_u = -1, min_v = 480, max_v = -1;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (f.idAt(u, v) == 0) continue;
      min_u = std::min(min_u, u), max_u = std::max(max_u, u);
      min_v = std::min(min_v, v), max_v = std::max(max_v, v);
    }
  }
  const Camera camera(astraIntrinsics(), cameraAlongX());
  double lo_u = 1e9, hi_u = -1e9, lo_v = 1e9, hi_v = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner(size.x() / 2 * ((c & 1) ? 1 : -1),
                                 size.y() / 2 * ((c & 2) ? 1 : -1),
                                 size.z() / 2 * ((c & 4) ? 1 : -1));
    const Eigen::Vector3d p = camera.project(box * corner);
    lo_u = std::min(lo_u, p.x()), hi_u = std::max(hi_u, p.x());
    lo_v = std::min(lo_v, p.y()), hi_v = std::max(hi_v, p.y());
  }
  // A pixel is drawn when its centre (c + 0.5) is covered.
  EXPECT_NEAR(min_u + 0.5, lo_u, 1.0);
  EXPECT_NEAR(max_u + 0.5, hi_u, 1.0);
  EXPECT_NEAR(min_v + 0.5, lo_v, 1.0);
  EXPECT_NEAR(max_v + 0.5, hi_v, 1.0);
}

TEST(DepthCamera, SphereSilhouetteHasThePinholeRadius) {
  sim::World world(still());
  const double radius = 0.1, distance = 1.2;
  world.addBody(shapeUrdf("ball", "<sphere radius='0.1'/>"), poseAt(distance, 0, 0), true, "ball");
  DepthCamera depth_camera(astraIntrinsics());
  const Frame f = depth_camera.capture(world, cameraAlongX());
  double area = 0;
  for (std::uint32_t id : f.ids) area += id != 0;
  const double fx = astraIntrinsics().fx;
  const double expected = fx * radius / std::sqrt(distance * distance - radius * radius);
  EXPECT_NEAR(std::sqrt(area / M_PI), expected, 1.0);
  // Its nearest point is on the axis, one radius before the centre.
  EXPECT_NEAR(f.depthAt(320, 240), distance - radius, 2e-3);
}

TEST(DepthCamera, SegmentationIdsNameTheBodiesAndLinks) {
  sim::World world(still());
  world.addBody(shapeUrdf("left_ball", "<sphere radius='0.08'/>"), poseAt(1.2, 0.3, 0), true,
                "left");
  world.addBody(shapeUrdf("right_block", "<box size='0.15 0.15 0.15'/>"), poseAt(1.2, -0.3, 0),
                true, "right");
  world.addStaticBox("table", {2, 2, 0.05}, poseAt(1.2, 0, -0.4));
  DepthCamera depth_camera(astraIntrinsics());
  const Camera camera(astraIntrinsics(), cameraAlongX());
  for (Segmentation level : {Segmentation::kBody, Segmentation::kLink}) {
    const Frame f = depth_camera.capture(world, cameraAlongX(), level);
    auto nameAt = [&](const Eigen::Vector3d& world_point) {
      const Eigen::Vector3d p = camera.project(world_point);
      return f.id_names.at(f.idAt(int(p.x()), int(p.y())));
    };
    const bool links = level == Segmentation::kLink;
    EXPECT_EQ(nameAt({1.2, 0.3, 0}), links ? "left/left_ball" : "left");
    EXPECT_EQ(nameAt({1.2, -0.3, 0}), links ? "right/right_block" : "right");
    EXPECT_EQ(nameAt({1.2, 0, -0.375}), "table");
    EXPECT_EQ(f.idAt(320, 10), 0u);  // sky
  }
}

TEST(DepthCamera, SameStateGivesIdenticalFrames) {
  sim::World world(still());
  world.addBody(shapeUrdf("ball2", "<sphere radius='0.1'/>"), poseAt(1.0, 0.05, 0.02), true,
                "ball");
  world.addStaticBox("table", {2, 2, 0.05}, poseAt(1.2, 0, -0.3));
  DepthCamera depth_camera(astraIntrinsics());
  const Frame a = depth_camera.capture(world, cameraAlongX(0.1));
  const Frame b = depth_camera.capture(world, cameraAlongX(0.1));
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.ids, b.ids);
  DepthCamera another(astraIntrinsics());
  EXPECT_EQ(another.capture(world, cameraAlongX(0.1)).depth, a.depth);
}

// A camera dropped while another lives (made for a new image size, as dataset generation does)
// takes only its own GL objects with it: the other still renders. Their objects have the same
// names in their two contexts, and GL deletes by name in whichever context is current: before
// the fix the first camera deleted the second's unit box, and the wall vanished.
TEST(DepthCamera, DroppingOneCameraLeavesAnotherRendering) {
  sim::World world(still());
  world.addBody(shapeUrdf("ball3", "<sphere radius='0.1'/>"), poseAt(1.0, 0.0, 0.0), true, "ball");
  // A static box: the renderer draws it with the unit box it makes when the camera is made.
  world.addStaticBox("wall", {0.02, 1, 1}, poseAt(2.0, 0, 0));
  auto first =
      std::make_unique<DepthCamera>(CameraIntrinsics::fromFieldOfView(320, 240, 1.1, 0.1, 8));
  const Frame before = first->capture(world, cameraAlongX());
  auto second = std::make_unique<DepthCamera>(astraIntrinsics());  // larger than the first
  first.reset();
  const Frame after = second->capture(world, cameraAlongX());
  int wall_before = 0, wall_after = 0, ball_after = 0;
  for (float d : before.depth) wall_before += std::abs(d - 1.99f) < 0.01f;
  for (float d : after.depth) {
    wall_after += std::abs(d - 1.99f) < 0.01f;
    ball_after += d > 0 && d < 1.0f;
  }
  EXPECT_GT(wall_before, 1000);
  EXPECT_GT(wall_after, 1000);
  EXPECT_GT(ball_after, 1000);
}

}  // namespace
}  // namespace orangesim::render
