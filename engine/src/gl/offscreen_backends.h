#pragma once
#include <memory>

#include "sky/context.h"

namespace sky::gl {
std::unique_ptr<Context> createEglContext(const ContextOptions& opts);
std::unique_ptr<Context> createOSMesaContext(const ContextOptions& opts);
std::unique_ptr<Context> createHostGlContext(GetProcAddressFn get_proc, const ContextOptions& opts);
}  // namespace sky::gl
