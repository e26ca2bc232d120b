#pragma once
// The GL context of this test process (backend from SKY_TEST_BACKEND, default egl) and a fixture
// that fails a test on any GL error raised while it ran.
#include <gtest/gtest.h>

#include "sky/context.h"

namespace sky::test {

Context& glContext();
Backend testBackend();
void releaseGlContext();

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
