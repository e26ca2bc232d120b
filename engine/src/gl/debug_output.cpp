#include "gl/debug_output.h"

#include <stdexcept>
#include <string>

#include "gl/gl.h"
#include "sky/log.h"

namespace sky::gl {
namespace {

void GLAD_API_PTR onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void* user) {
  (void)source;
  (void)id;
  (void)user;
  const bool is_error = type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
  if (is_error) errorCounter().fetch_add(1);
  const LogLevel level = is_error ? LogLevel::Error
                         : severity == GL_DEBUG_SEVERITY_MEDIUM ? LogLevel::Warning
                                                                : LogLevel::Debug;
  log(level, "GL: " + std::string(message, static_cast<size_t>(length)));
}

}  // namespace

std::atomic<int>& errorCounter() {
  static std::atomic<int> counter{0};
  return counter;
}

void initializeGl(LoaderFn get_proc, bool debug) {
  const int version = skyGladLoadGL(reinterpret_cast<GLADloadfunc>(get_proc));
  if (version == 0) throw std::runtime_error("could not load GL entry points through the backend");
  if (GLAD_VERSION_MAJOR(version) < 4 ||
      (GLAD_VERSION_MAJOR(version) == 4 && GLAD_VERSION_MINOR(version) < 5)) {
    throw std::runtime_error("the context gives OpenGL " + std::to_string(GLAD_VERSION_MAJOR(version)) +
                             "." + std::to_string(GLAD_VERSION_MINOR(version)) + "; 4.5 core is required");
  }
  if (debug) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive on the offending call's stack
    glDebugMessageCallback(onDebugMessage, nullptr);
    // Notifications (buffer placement hints etc.) are noise at every frame.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                          GL_FALSE);
  }
}

}  // namespace sky::gl
