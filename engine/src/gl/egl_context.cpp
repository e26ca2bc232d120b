// EGL backend: surfaceless platform (EGL_MESA_platform_surfaceless) by default, the EGL device
// platform (EGL_EXT_platform_device) as fallback. No window, no config: rendering goes to the
// engine's own framebuffers.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "gl/context_base.h"
#include "gl/offscreen_backends.h"

namespace sky::gl {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string eglErrorString(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(e));
  return buf;
}

void* eglProc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

class EglContext final : public ContextBase {
 public:
  explicit EglContext(const ContextOptions& opts) {
    const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) throw std::runtime_error("EGL: eglGetPlatformDisplayEXT is missing");

    // SKY_EGL_PLATFORM=device skips the surfaceless platform (to exercise the fallback).
    const char* forced = std::getenv("SKY_EGL_PLATFORM");
    const bool want_surfaceless = !forced || std::strcmp(forced, "device") != 0;
    const char* platform = nullptr;
    if (want_surfaceless && hasExtension(client_ext, "EGL_MESA_platform_surfaceless")) {
      display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      platform = "egl-surfaceless";
      if (display_ != EGL_NO_DISPLAY && !eglInitialize(display_, nullptr, nullptr)) {
        display_ = EGL_NO_DISPLAY;
      }
    }
    if (display_ == EGL_NO_DISPLAY && hasExtension(client_ext, "EGL_EXT_platform_device")) {
      display_ = openDeviceDisplay(get_platform_display);
      platform = "egl-device";
    }
    if (display_ == EGL_NO_DISPLAY) {
      throw std::runtime_error("EGL: neither the surfaceless nor the device platform gave a display");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: desktop OpenGL is not supported");

    const char* dpy_ext = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(dpy_ext, "EGL_KHR_surfaceless_context")) {
      throw std::runtime_error("EGL: EGL_KHR_surfaceless_context is missing");
    }
    EGLConfig config = nullptr;  // EGL_KHR_no_config_context
    if (!hasExtension(dpy_ext, "EGL_KHR_no_config_context")) {
      const EGLint cfg_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(display_, cfg_attribs, &config, 1, &n) || n < 1) {
        throw std::runtime_error("EGL: no OpenGL config");
      }
    }
    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                  EGL_CONTEXT_MINOR_VERSION, 5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_CONTEXT_OPENGL_DEBUG, opts.debug ? EGL_TRUE : EGL_FALSE,
                                  EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctx_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw std::runtime_error("EGL: could not create a 4.5 core context (error " +
                               eglErrorString(eglGetError()) + ")");
    }
    makeCurrent();
    initialize(eglProc, opts, platform);
  }

  ~EglContext() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }

  void makeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error("EGL: eglMakeCurrent failed (error " + eglErrorString(eglGetError()) + ")");
    }
  }

 private:
  static EGLDisplay openDeviceDisplay(PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!query_devices) return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices(16, devices, &count)) return EGL_NO_DISPLAY;
    for (EGLint i = 0; i < count; ++i) {
      EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    }
    return EGL_NO_DISPLAY;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<Context> createEglContext(const ContextOptions& opts) {
  return std::make_unique<EglContext>(opts);
}

}  // namespace sky::gl
