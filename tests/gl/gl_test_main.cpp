#include <cstdlib>
#include <memory>
#include <string>

#include "gl_test_env.h"

namespace sky::test {
namespace {
std::unique_ptr<Context> g_context;
}

Backend testBackend() {
  const char* b = std::getenv("SKY_TEST_BACKEND");
  const std::string name = b && *b ? b : "egl";
  if (name == "egl-device") {
    ::setenv("SKY_EGL_PLATFORM", "device", 1);  // read by the EGL backend
    return Backend::Egl;
  }
  return parseBackend(name);
}

Context& glContext() {
  if (!g_context) g_context = createOffscreenContext(testBackend());
  return *g_context;
}

void releaseGlContext() { g_context.reset(); }

}  // namespace sky::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  sky::test::releaseGlContext();  // before static destruction, while the GL library is alive
  return rc;
}
