// The off-screen framebuffer: colour, ids and depth cleared and read back top row first, and
// sizes the GL cannot have are errors.
#include "render/framebuffer.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/gl_context.h"

namespace orangesim::render {
namespace {

TEST(Framebuffer, ClearsColourIdsAndDepthAndReadsThemTopRowFirst) {
  GlContext context;
  Framebuffer fb(64, 48);
  const float blue[4] = {0.25f, 0.5f, 1.0f, 1.0f};
  fb.bindAndClear(blue, 7);
  // Mark the image's top row (GL's last) with another id and colour.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, fb.height() - 1, fb.width(), 1);
  const GLuint nine[4] = {9, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 1, nine);
  const float red[4] = {1, 0, 0, 1};
  glClearBufferfv(GL_COLOR, 0, red);
  glDisable(GL_SCISSOR_TEST);

  const auto ids = fb.readIds();
  ASSERT_EQ(ids.size(), 64u * 48u);
  EXPECT_EQ(ids[0], 9u);  // top row
  EXPECT_EQ(ids[63], 9u);
  EXPECT_EQ(ids[64], 7u);           // second row
  EXPECT_EQ(ids[64 * 48 - 1], 7u);  // bottom row
  const auto rgb = fb.readRgb();
  ASSERT_EQ(rgb.size(), 64u * 48u * 3u);
  EXPECT_EQ(rgb[0], 255);
  EXPECT_EQ(rgb[1], 0);
  const std::size_t below = 64 * 3;  // first pixel of the second row
  EXPECT_EQ(rgb[below + 0], 64);
  EXPECT_EQ(rgb[below + 1], 128);
  EXPECT_EQ(rgb[below + 2], 255);
  for (float d : fb.readDepth()) ASSERT_EQ(d, 1.0f);
}

TEST(Framebuffer, ImpossibleSizeIsAnError) {
  GlContext context;
  EXPECT_THROW(Framebuffer(0, 10), Error);
  EXPECT_THROW(Framebuffer(10, -1), Error);
  EXPECT_THROW(Framebuffer(1 << 20, 10), Error);
}

}  // namespace
}  // namespace orangesim::render
