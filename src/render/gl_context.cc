#include "render/gl_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <functional>
#include <mutex>
#include <vector>

#include "core/error.h"
#include "core/log.h"

namespace orangesim::render {

struct GlContext::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;  // only the pbuffer platform has one
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error " + std::to_string(e);
  }
}

// Initialises `display` and makes a 3.3 core context on it, current with `surface` (or none).
// Returns an empty string on success, else why it failed; cleans up after a failure.
std::string makeContext(EGLDisplay display, bool pbuffer, GlContext::Egl& out) {
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return "eglInitialize: " + eglErrorName(eglGetError());
  auto fail = [&](const std::string& why) {
    if (out.surface != EGL_NO_SURFACE) eglDestroySurface(display, out.surface);
    out.surface = EGL_NO_SURFACE;
    eglTerminate(display);
    return why + ": " + eglErrorName(eglGetError());
  };
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(OpenGL)");
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, pbuffer ? EGL_PBUFFER_BIT : 0,
                                      EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1)
    return fail("no OpenGL config");
  if (pbuffer) {
    const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    out.surface = eglCreatePbufferSurface(display, config, size);
    if (out.surface == EGL_NO_SURFACE) return fail("eglCreatePbufferSurface");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                       3,
                                       EGL_CONTEXT_MINOR_VERSION,
                                       3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                       EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context");
  if (!eglMakeCurrent(display, out.surface, out.surface, context)) {
    eglDestroyContext(display, context);
    return fail("eglMakeCurrent");
  }
  out.display = display;
  out.context = context;
  return "";
}

}  // namespace

GlContext::GlContext() : egl_(std::make_unique<Egl>()) {
  std::string tried;
  auto attempt = [&](const std::string& name, const std::function<EGLDisplay()>& display,
                     bool pbuffer) {
    if (egl_->context != EGL_NO_CONTEXT) return;
    const std::string why = makeContext(display(), pbuffer, *egl_);
    if (why.empty()) {
      platform_ = name;
    } else {
      tried += (tried.empty() ? "" : "; ") + name + ": " + why;
    }
  };
  const bool client_platforms = epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_base");
  if (client_platforms &&
      epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_MESA_platform_surfaceless")) {
    attempt(
        "surfaceless",
        [] {
          return eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                          nullptr);
        },
        false);
  } else {
    tried = "surfaceless: EGL_MESA_platform_surfaceless missing";
  }
  attempt(
      "pbuffer", [] { return eglGetDisplay(EGL_DEFAULT_DISPLAY); }, true);
  if (client_platforms && epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(std::size_t(std::max(count, 0)));
    if (count > 0) eglQueryDevicesEXT(count, devices.data(), &count);
    for (EGLint i = 0; i < count; ++i) {
      attempt(
          "device " + std::to_string(i),
          [&] {
            return eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[std::size_t(i)],
                                            nullptr);
          },
          false);
    }
  }
  if (egl_->context == EGL_NO_CONTEXT) {
    throw Error(
        "no headless OpenGL 3.3 context through EGL (install Mesa's libegl-mesa0 and "
        "libgl1-mesa-dri; scripts/setup.sh does): " +
        tried);
  }
  version_ = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  static std::once_flag logged;
  std::call_once(logged, [&] {
    log().info("render: EGL {} ({}), OpenGL {} on {}", platform_,
               eglQueryString(egl_->display, EGL_VENDOR), version_, renderer_);
  });
}

GlContext::~GlContext() {
  eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(egl_->display, egl_->context);
  if (egl_->surface != EGL_NO_SURFACE) eglDestroySurface(egl_->display, egl_->surface);
  // The display stays initialised: EGL displays are shared per process, and terminating one
  // would pull it from under another context.
}

void GlContext::makeCurrent() {
  if (!eglMakeCurrent(egl_->display, egl_->surface, egl_->surface, egl_->context))
    throw Error("render: eglMakeCurrent failed: " + eglErrorName(eglGetError()));
}

}  // namespace orangesim::render
