#include <cstdlib>
#include <string>

#include "gl/debug_output.h"
#include "gl/gl.h"
#include "gl/handles.h"
#include "gl_test_env.h"

namespace sky::test {
namespace {

class ContextTest : public GlTest {};

TEST_F(ContextTest, GivesOpenGL45CoreWithDebugOutput) {
  const ContextInfo& info = glContext().info();
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_NE(info.version.find("4.5"), std::string::npos) << info.version;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT));
  const char* forced = std::getenv("SKY_EGL_PLATFORM");
  const std::string expected_prefix = testBackend() == Backend::OSMesa ? "osmesa"
                                      : forced && std::string(forced) == "device" ? "egl-device"
                                                                                  : "egl-surfaceless";
  EXPECT_EQ(info.backend.rfind(expected_prefix, 0), 0u) << info.backend;
}

TEST_F(ContextTest, ErrorsAreCountedSoTestsCanFailOnThem) {
  const int before = glContext().glErrorCount();
  glBindTexture(0x1234, 0);  // GL_INVALID_ENUM on purpose
  gl::pollErrors("ErrorsAreCounted");  // the debug callback may already have counted it
  const int raised = glContext().glErrorCount() - before;
  EXPECT_GE(raised, 1);
  // Leave the fixture's count as it found it would hide a real error; instead compensate here.
  gl::errorCounter().fetch_sub(raised);
}

}  // namespace
}  // namespace sky::test
