#include "gl/context_base.h"

#include "gl/debug_output.h"
#include "gl/gl.h"

namespace sky::gl {

void ContextBase::initialize(void* (*get_proc)(const char*), const ContextOptions& opts,
                             const char* backend) {
  initializeGl(get_proc, opts.debug);
  errors_at_creation_ = errorCounter().load();
  info_.backend = backend;
  info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  info_.debug_output = opts.debug;
}

}  // namespace sky::gl

namespace sky::gl {
int ContextBase::glErrorCount() const { return errorCounter().load() - errors_at_creation_; }
}  // namespace sky::gl
