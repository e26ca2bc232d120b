// OSMesa backend: a 4.5 core context made with OSMesaCreateContextAttribs. OSMesa insists on a
// colour buffer for OSMesaMakeCurrent; the engine renders to its own framebuffers, so a 1x1
// buffer is enough.
#include <GL/osmesa.h>

#include <array>
#include <memory>
#include <stdexcept>

#include "gl/context_base.h"
#include "gl/offscreen_backends.h"

namespace sky::gl {
namespace {

void* osmesaProc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OSMesaGlContext final : public ContextBase {
 public:
  explicit OSMesaGlContext(const ContextOptions& opts) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: could not create a 4.5 core context");
    makeCurrent();
    initialize(osmesaProc, opts, "osmesa");
  }

  ~OSMesaGlContext() override {
    if (context_) OSMesaDestroyContext(context_);
  }

  void makeCurrent() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
    }
  }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<Context> createOSMesaContext(const ContextOptions& opts) {
  return std::make_unique<OSMesaGlContext>(opts);
}

}  // namespace sky::gl
