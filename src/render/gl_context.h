// render: a headless OpenGL 3.3+ core-profile context through EGL, with no display and no GPU
// needed (Mesa's llvmpipe renders on the CPU). It tries, in order, Mesa's surfaceless platform,
// the default EGL display with a 1x1 pbuffer, then each EGL device; the first that gives a
// context wins and is logged once (platform, vendor, renderer).
#pragma once

#include <memory>
#include <string>

namespace orangesim::render {

class GlContext {
 public:
  // Creates the context and makes it current on this thread. Throws orangesim::Error, naming
  // every platform tried and why it failed, when no EGL platform gives an OpenGL 3.3 context.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (a context is used by one thread at a
  // time).
  void makeCurrent();

  const std::string& platform() const { return platform_; }  // "surfaceless", "pbuffer", "device"
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER, e.g. llvmpipe
  const std::string& version() const { return version_; }    // GL_VERSION

  struct Egl;  // the EGL handles (gl_context.cc)

 private:
  std::unique_ptr<Egl> egl_;
  std::string platform_, renderer_, version_;
};

}  // namespace orangesim::render
