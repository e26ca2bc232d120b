#pragma once
#include "sky/context.h"

namespace sky::gl {

// Shared bookkeeping of the three backends: the info block and the GL error counter that the
// debug callback and polled glGetError feed.
class ContextBase : public Context {
 public:
  const ContextInfo& info() const override { return info_; }
  int glErrorCount() const override;

 protected:
  // Loads GL through `get_proc` (the context must be current) and fills info_.
  void initialize(void* (*get_proc)(const char*), const ContextOptions& opts, const char* backend);

  ContextInfo info_;
  int errors_at_creation_ = 0;
};

}  // namespace sky::gl
