#pragma once
#include <atomic>

namespace sky::gl {

// Loads the glad GL entry points through `get_proc`, checks for a 4.5 core context and, when
// `debug` is set, routes KHR_debug messages to the engine log. Throws std::runtime_error if the
// context is unusable.
using LoaderFn = void* (*)(const char*);
void initializeGl(LoaderFn get_proc, bool debug);

// GL errors seen in this process: debug messages of type ERROR or severity HIGH, and errors
// found by pollErrors(). One backend per process, so one counter.
std::atomic<int>& errorCounter();

}  // namespace sky::gl
