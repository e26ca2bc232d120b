#pragma once
// The GL context of this test process (backend from SKY_TEST_BACKEND, default egl) and a fixture
// that fails a test on any GL error raised while it ran.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "sky/context.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {

Context& glContext();
Backend testBackend();
void releaseGlContext();

// Whether the next frame of the renderer's scene view runs `pass` (planned and not up to date).
inline bool passDue(Renderer& r, const std::string& pass) {
  const std::vector<std::string> due = sky::testing::passesDue(r, r.sceneView());
  return std::find(due.begin(), due.end(), pass) != due.end();
}

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override { errors_before_ = glContext().glErrorCount(); }
  void TearDown() override {
    EXPECT_EQ(glContext().glErrorCount(), errors_before_) << "GL errors were raised (see the log)";
  }

 private:
  int errors_before_ = 0;
};

}  // namespace sky::test
