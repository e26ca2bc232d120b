// Synchronous pass timing reports only GPU times that can be true: each pass runs between two
// glFinish calls, so its GL_TIME_ELAPSED cannot exceed the wall time between them. llvmpipe
// breaks that for a draw timed after compute-only passes (the LUT rebuild): its result is the
// clock since boot, hours. Such a time is reported as -1 (unavailable), never as a number.
#include <cstdio>

#include "gl_test_env.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class PassTimingTest : public GlTest {};

TEST_F(PassTimingTest, GpuTimesAreWithinTheirWallTimeOrUnavailable) {
  Renderer renderer(glContext());  // synchronous timing is the default
  Scene s;
  s.width = 64;
  s.height = 32;
  renderer.setScene(s);
  renderer.renderFrame();  // warm-up: shader compilation
  for (int frame = 0; frame < 2; ++frame) {
    sky::testing::invalidateLuts(renderer);  // compute passes, then the sky draw
    const std::vector<PassTime> times = renderer.renderFrame();
    ASSERT_FALSE(times.empty());
    for (const PassTime& t : times) {
      std::printf("  frame %d pass %-24s gpu %12.3f ms  wall %9.3f ms\n", frame, std::string(t.name).c_str(), t.gpu_ms,
                  t.cpu_ms);
      EXPECT_GT(t.cpu_ms, 0.0) << t.name;
      if (t.gpu_ms == -1.0) continue;
      EXPECT_GE(t.gpu_ms, 0.0) << t.name;
      EXPECT_LE(t.gpu_ms, t.cpu_ms + 0.5) << t.name << ": a GPU time longer than the wall time around it";
    }
  }
}

}  // namespace
}  // namespace sky::test
