#include "gl/handles.h"

#include <cstdio>

#include "gl/debug_output.h"
#include "sky/log.h"

namespace sky::gl {

int pollErrors(const char* where) {
  int n = 0;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "GL error 0x%04x after %s", e, where);
    log(LogLevel::Error, buf);
    ++n;
    errorCounter().fetch_add(1);
  }
  return n;
}

}  // namespace sky::gl
