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

// The equirect capture the accuracy tests compare with the reference's grid: w x h pixels around
// the sun's azimuth, the camera at `altitude_m` above the origin, the sun at `sun_zenith_deg`.
inline Scene equirectScene(int w, int h, double altitude_m, double sun_zenith_deg) {
  Scene s;
  s.width = w;
  s.height = h;
  s.camera.projection = Projection::Equirect;
  s.camera.altitude_m = altitude_m;
  s.sun.zenith_deg = sun_zenith_deg;
  return s;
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
