// render: an off-screen framebuffer with the three images a camera frame needs: colour (RGBA8),
// an integer id per pixel (R32UI, for segmentation) and float depth (DEPTH32F). Needs a current
// GlContext. Read-backs are row-major with row 0 at the top of the image (GL's is at the bottom).
#pragma once

#include <cstdint>
#include <vector>

namespace orangesim::render {

class Framebuffer {
 public:
  // Throws orangesim::Error for a size that is not positive or larger than the GL allows.
  Framebuffer(int width, int height);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Binds it for drawing (and sets the viewport), then clears colour to `rgba`, ids to `id` and
  // depth to the far plane.
  void bindAndClear(const float rgba[4], std::uint32_t id);

  std::vector<std::uint8_t> readRgb() const;  // 3 bytes a pixel
  std::vector<std::uint32_t> readIds() const;
  std::vector<float> readDepth() const;  // window depth in [0, 1], 1 at the far plane

 private:
  int width_, height_;
  unsigned framebuffer_ = 0;
  unsigned colour_ = 0, ids_ = 0, depth_ = 0;  // renderbuffers
};

}  // namespace orangesim::render
