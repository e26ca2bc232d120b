// A frame where only the camera moved: the host's per-frame cost on the CPU. It must not
// validate, replan or build strings: after a warm-up, render(view) with a new view matrix runs no
// planning (the plan count stays) and makes no heap allocation in the process (operator new is
// counted while it runs). Its wall time at 16 x 16 without pass timing (what the engine itself
// costs, the GPU work being negligible at that size) is printed beside the scene-file route
// (setScene + renderFrame every frame), for docs/architecture.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_test_env.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace sky::test {
namespace {

class CameraFrameTest : public GlTest {};

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The camera turned in place (an eye-space rotation: its position stays).
View turned(const View& base, double degrees) {
  View v = base;
  v.view = glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::dvec3(0, 1, 0)) * base.view;
  return v;
}

// The camera moved (up by `metres`): the sky-view LUT follows it, still no plan or allocation.
View raised(const View& base, double metres) {
  View v = base;
  v.view = glm::translate(base.view, glm::dvec3(0, 0, -metres));
  return v;
}

TEST_F(CameraFrameTest, CameraOnlyFramesNeitherReplanNorAllocate) {
  RendererOptions o;
  o.timing = PassTiming::Off;
  Renderer r(glContext(), o);
  Scene s;
  s.width = s.height = 16;
  r.setScene(s);
  const View base = r.sceneView();
  for (int i = 0; i < 3; ++i) r.render(turned(base, i));  // warm-up: compile, allocate, build LUTs
  const long long plans = sky::testing::planBuilds(r);
  long allocations = 0;
  // Renders `frames` views, counting the allocations; returns the wall time of each (us).
  const auto timed = [&](int frames, auto view_of) {
    std::vector<double> us;
    for (int i = 0; i < frames; ++i) {
      const View v = view_of(i);
      g_allocations = 0;
      const auto t0 = std::chrono::steady_clock::now();
      g_counting = true;
      r.render(v);
      g_counting = false;
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      allocations += g_allocations;
    }
    return us;
  };
  const std::vector<double> host_us = timed(200, [&](int i) { return turned(base, 0.01 * i); });
  // Moving frames: the per-view LUT is rebuilt, nothing else changes on the CPU side.
  const std::vector<double> moving_us = timed(20, [&](int i) { return raised(base, 1.0 + i); });
  EXPECT_EQ(sky::testing::planBuilds(r), plans) << "a camera-only frame replanned";
  EXPECT_EQ(allocations, 0) << "heap allocations in 220 camera-only frames";
  // The scene-file route for comparison: the whole scene set every frame.
  std::vector<double> scene_us;
  for (int i = 0; i < 200; ++i) {
    s.camera.heading_deg = 30 + 0.01 * i;
    const auto t0 = std::chrono::steady_clock::now();
    r.setScene(s);
    r.renderFrame();
    scene_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("camera-only frame at 16x16, no pass timing: turning render(view) %.1f us, setScene + renderFrame "
              "%.1f us (medians of 200); moving (sky-view LUT rebuilt, GPU work) %.0f us\n",
              medianOf(host_us), medianOf(scene_us), medianOf(moving_us));
}

}  // namespace
}  // namespace sky::test
