// Host backend: the integrator's (or GLFW's) current context. The engine loads GL through the
// host's get-proc-address and never creates, destroys or switches the context.
#include <memory>

#include "gl/context_base.h"
#include "gl/offscreen_backends.h"

namespace sky::gl {
namespace {

class HostGlContext final : public ContextBase {
 public:
  HostGlContext(GetProcAddressFn get_proc, const ContextOptions& opts) {
    initialize(get_proc, opts, "host");
  }
  void makeCurrent() override {}  // the host owns currency
};

}  // namespace

std::unique_ptr<Context> createHostGlContext(GetProcAddressFn get_proc, const ContextOptions& opts) {
  return std::make_unique<HostGlContext>(get_proc, opts);
}

}  // namespace sky::gl
