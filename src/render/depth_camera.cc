#include "render/depth_camera.h"

#include <epoxy/gl.h>

#include <map>

#include "core/error.h"
#include "render/framebuffer.h"
#include "render/gl_context.h"
#include "render/scene_renderer.h"

namespace orangesim::render {

struct DepthCamera::Gl {
  GlContext context;
  Framebuffer framebuffer;
  SceneRenderer scene;
  explicit Gl(const CameraIntrinsics& k) : framebuffer(k.width, k.height) {}
};

DepthCamera::DepthCamera(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  intrinsics_.check();
  gl_ = std::make_unique<Gl>(intrinsics_);
}

DepthCamera::~DepthCamera() {
  // Its framebuffer and meshes are deleted in whichever context is current: make that its own,
  // or another camera's objects of the same names would go instead.
  if (!gl_) return;
  try {
    gl_->context.makeCurrent();
  } catch (const Error&) {
  }
}

Frame DepthCamera::capture(const sim::World& world, const Pose& world_from_optical,
                           Segmentation segmentation) {
  const Camera camera(intrinsics_, world_from_optical);
  gl_->context.makeCurrent();
  const float background[4] = {0, 0, 0, 1};
  gl_->framebuffer.bindAndClear(background, 0);

  Frame f;
  f.width = intrinsics_.width;
  f.height = intrinsics_.height;
  f.id_names.push_back("");
  const auto& bodies = world.bodies();
  auto bodyName = [&](int b) {
    return b < int(bodies.size()) ? bodies[std::size_t(b)]->name()
                                  : world.staticBoxes()[std::size_t(b) - bodies.size()].name;
  };
  std::map<std::pair<int, std::string>, std::uint32_t> ids;
  gl_->scene.draw(world, camera, [&](int body, const std::string& link) {
    const std::pair<int, std::string> key{body, segmentation == Segmentation::kLink ? link : ""};
    auto it = ids.find(key);
    if (it == ids.end()) {
      it = ids.emplace(key, std::uint32_t(f.id_names.size())).first;
      f.id_names.push_back(bodyName(body) + (key.second.empty() ? "" : "/" + key.second));
    }
    return it->second;
  });
  glFinish();

  f.rgb = gl_->framebuffer.readRgb();
  f.ids = gl_->framebuffer.readIds();
  f.depth = gl_->framebuffer.readDepth();
  for (float& d : f.depth) {
    const double z = camera.depthFromWindow(d);
    d = (z >= intrinsics_.near && z <= intrinsics_.far) ? float(z) : 0.0f;
  }
  return f;
}

}  // namespace orangesim::render
