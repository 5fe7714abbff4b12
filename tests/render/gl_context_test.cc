// The headless EGL context, on whatever EGL the machine has (in CI: Mesa's llvmpipe, no
// display, no GPU).
#include "render/gl_context.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "core/error.h"
#include "render/framebuffer.h"

namespace orangesim::render {
namespace {

TEST(GlContext, GivesAnOpenGl33CoreContextWithoutADisplay) {
  GlContext context;
  EXPECT_FALSE(context.platform().empty());
  EXPECT_FALSE(context.renderer().empty());
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(context.version().c_str(), "%d.%d", &major, &minor), 2);
  EXPECT_GE(major * 10 + minor, 33) << context.version();
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(GlContext, SeveralContextsOneAfterAnother) {
  for (int i = 0; i < 3; ++i) {
    GlContext context;
    Framebuffer fb(8, 8);
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1};
    fb.bindAndClear(grey, 3);
    EXPECT_EQ(fb.readIds()[0], 3u);
  }
}

}  // namespace
}  // namespace orangesim::render
