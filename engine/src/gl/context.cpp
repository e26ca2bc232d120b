#include "sky/context.h"

#include <stdexcept>

#include "gl/offscreen_backends.h"
#include "sky/model/json_text.h"

namespace sky {

Backend parseBackend(const std::string& name) {
  if (name == "egl") return Backend::Egl;
  if (name == "osmesa") return Backend::OSMesa;
  throw std::invalid_argument("--backend must be one of egl|osmesa (got '" + model::printableKey(name) + "')");
}

std::string backendName(Backend b) {
  switch (b) {
    case Backend::Egl: return "egl";
    case Backend::OSMesa: return "osmesa";
    case Backend::Host: return "host";
  }
  return "?";
}

std::unique_ptr<Context> createOffscreenContext(Backend backend, const ContextOptions& opts) {
  switch (backend) {
    case Backend::Egl: return gl::createEglContext(opts);
    case Backend::OSMesa: return gl::createOSMesaContext(opts);
    case Backend::Host: break;
  }
  throw std::invalid_argument("createOffscreenContext: the host backend wraps an existing context; "
                              "use createHostContext");
}

std::unique_ptr<Context> createHostContext(GetProcAddressFn get_proc, const ContextOptions& opts) {
  return gl::createHostGlContext(get_proc, opts);
}

}  // namespace sky
