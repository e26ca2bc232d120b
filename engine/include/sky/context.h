#pragma once
// A GL 4.5 core context the engine renders with. Three backends: EGL surfaceless (default
// offscreen; EGL device platform as fallback), OSMesa, and a host context (a GLFW window or an
// integrator's current context). Creating a Context loads the glad GL loader with that backend's
// get-proc-address, so every engine GL call reaches this context and no other. One backend per
// process.
#include <memory>
#include <string>

namespace sky {

enum class Backend { Egl, OSMesa, Host };

Backend parseBackend(const std::string& name);  // "egl" | "osmesa"; throws naming the choices
std::string backendName(Backend b);

using GetProcAddressFn = void* (*)(const char* name);

struct ContextInfo {
  std::string backend;      // "egl-surfaceless", "egl-device", "osmesa", "host"
  std::string renderer;     // GL_RENDERER
  std::string version;      // GL_VERSION
  bool debug_output = false;  // KHR_debug messages are routed to the engine log
};

class Context {
 public:
  virtual ~Context() = default;
  virtual void makeCurrent() = 0;
  virtual const ContextInfo& info() const = 0;
  // GL errors and high-severity debug messages seen since creation (tests fail on any).
  virtual int glErrorCount() const = 0;
};

struct ContextOptions {
  bool debug = true;  // request a debug context and route KHR_debug output to the log
};

// Creates an offscreen context (Egl or OSMesa) and makes it current.
// Throws std::runtime_error with the backend's reason when it cannot.
std::unique_ptr<Context> createOffscreenContext(Backend backend, const ContextOptions& opts = {});

// Wraps the caller's current context (GLFW window, engine integration). The engine never owns
// it: it loads GL functions through `get_proc` and leaves the context's lifetime to the host.
std::unique_ptr<Context> createHostContext(GetProcAddressFn get_proc, const ContextOptions& opts = {});

}  // namespace sky
