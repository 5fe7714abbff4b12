// Drawing a world into a framebuffer: a body's visual lands where the camera model puts it, with
// the id the caller gives its body and link, and the depth of its face; static boxes come after
// the bodies.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include "render/camera.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "sim/world.h"

namespace orangesim::render {
namespace {

TEST(SceneRenderer, DrawsBodiesAndBoxesWithTheirIds) {
  GlContext context;
  sim::WorldSettings still;
  still.gravity.setZero();
  sim::World world(still);
  world.addBody(sim::parseUrdf("<robot name='b'><link name='cube'><inertial><mass value='1'/>"
                               "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/>"
                               "</inertial><visual><geometry><box size='0.2 0.2 0.2'/>"
                               "</geometry></visual></link></robot>",
                               "/virtual/cube.urdf"),
                poseAt(1, 0, 0), true, "cube");
  world.addStaticBox("wall", {0.1, 4, 4}, poseAt(3, 0, 0));
  const Camera camera(CameraIntrinsics::fromFieldOfView(64, 48, 1.0, 0.1, 10),
                      lookAt({0, 0, 0}, {1, 0, 0}));
  Framebuffer fb(64, 48);
  const float black[4] = {0, 0, 0, 1};
  fb.bindAndClear(black, 0);
  SceneRenderer renderer;
  renderer.draw(world, camera, [](int body, const std::string& link) {
    return std::uint32_t(10 * (body + 1) + (link.empty() ? 0 : 1));
  });
  const auto ids = fb.readIds();
  const auto depth = fb.readDepth();
  const std::size_t centre = 24 * 64 + 32, corner = 0;
  EXPECT_EQ(ids[centre], 11u);  // body 0, link "cube"
  EXPECT_EQ(ids[corner], 20u);  // the wall: after the one body, no link
  // The cube's near face is 0.9 m ahead along the optical axis.
  EXPECT_NEAR(camera.depthFromWindow(depth[centre]), 0.9, 1e-3);
  EXPECT_NEAR(camera.depthFromWindow(depth[corner]), 2.95, 1e-2);
}

}  // namespace
}  // namespace orangesim::render
