// render: the camera a trial sees the world through. One capture draws the world's current state
// off screen (EGL, no display) and reads back metric depth, shaded RGB and segmentation. The same
// world state and camera give the same images, bit for bit.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "sim/world.h"

namespace orangesim::render {

enum class Segmentation {
  kBody,  // one id per body (and per static box)
  kLink,  // one id per link of every body
};

struct Frame {
  int width = 0, height = 0;
  // Row-major, row 0 at the top. Depth along the optical axis (m), 0 where nothing lies within
  // the clip range; RGB 3 bytes a pixel; ids 0 where nothing was drawn.
  std::vector<float> depth;
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint32_t> ids;
  // What each id is: id_names[id] is "BODY" or "BODY/LINK" (id_names[0] is "" for nothing).
  std::vector<std::string> id_names;

  float depthAt(int column, int row) const { return depth[std::size_t(row * width + column)]; }
  std::uint32_t idAt(int column, int row) const { return ids[std::size_t(row * width + column)]; }
};

class DepthCamera {
 public:
  // Creates the EGL context, the framebuffer and the shaders (throws orangesim::Error when the
  // machine has no usable EGL).
  explicit DepthCamera(const CameraIntrinsics& intrinsics);
  ~DepthCamera();

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  Frame capture(const sim::World& world, const Pose& world_from_optical,
                Segmentation segmentation = Segmentation::kBody);

 private:
  struct Gl;
  CameraIntrinsics intrinsics_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace orangesim::render
