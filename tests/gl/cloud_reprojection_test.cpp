// cloud_reprojection: the clouds' temporal reprojection (clouds.quality.reprojection). On a
// static camera the resolved layer becomes each pixel's mean of its own fresh samples: after N
// frames it is the full-resolution march (same jitter, to float rounding), and with jitter on
// its error against a converged high-step march falls with the frames. A turned camera and a
// moved field reject/clamp the history instead of ghosting. The plan marches 1/N of the
// samples and allocates history only with reprojection on; the frame is >= 8x cheaper at 1/16.
// Scenes are 160x90 with few steps (llvmpipe is slow).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cloud_test_scene.h"
#include "clouds/cloud_reprojection_plan.h"
#include "gl_test_env.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

constexpr int kW = 160, kH = 90;

Scene staticScene(int pixels) {
  Scene s = smallCloudScene(kW, kH);
  s.clouds.quality.reprojection = pixels > 0;
  if (pixels > 0) s.clouds.quality.reprojection_pixels = pixels;
  return s;
}

class CloudReprojectionTest : public GlTest {
 protected:
  static void TearDownTestSuite() { renderer_.reset(); }
  // One renderer per test process (the noise volumes take seconds to build); `jitter` false
  // puts the march's samples at its steps' midpoints.
  static Renderer& renderer(bool jitter = true) {
    if (!renderer_ || jitter_ != jitter) {
      RendererOptions o;
      o.cloud_jitter = jitter;
      renderer_ = std::make_unique<Renderer>(glContext(), o);
      jitter_ = jitter;
    }
    return *renderer_;
  }
  // Renders `frames` frames of `s` (set once) and returns the cloud layer after the last.
  static Image render(const Scene& s, int frames, bool jitter = true) {
    Renderer& r = renderer(jitter);
    r.setScene(s);
    for (int f = 0; f < frames; ++f) r.renderFrame();
    const Image layer = r.readCloudLayer();
    const CloudImageStats st = cloudImageStats(layer);
    EXPECT_TRUE(st.finite && st.non_negative && st.transmittance_in_range) << "after " << frames << " frames";
    EXPECT_TRUE(finiteNonNegative(r.readRadiance())) << "composited radiance";
    return layer;
  }

 private:
  static std::unique_ptr<Renderer> renderer_;
  static bool jitter_;
};
std::unique_ptr<Renderer> CloudReprojectionTest::renderer_;
bool CloudReprojectionTest::jitter_ = true;

// Relative L1 error of L_c (sum |L - L_ref| / sum L_ref over the rgb channels) and the mean
// |T_c - T_ref|.
struct CloudError {
  double radiance = 0, transmittance = 0;
};
CloudError cloudError(const Image& a, const Image& ref) {
  EXPECT_EQ(a.pixels.size(), ref.pixels.size());
  double dl = 0, l = 0, dt = 0;
  for (size_t i = 0; i < std::min(a.pixels.size(), ref.pixels.size()); ++i) {
    if (i % 4 == 3) {
      dt += std::abs(a.pixels[i] - ref.pixels[i]);
    } else {
      dl += std::abs(a.pixels[i] - ref.pixels[i]);
      l += std::abs(ref.pixels[i]);
    }
  }
  return {dl / std::max(l, 1e-30), dt / (static_cast<double>(ref.pixels.size()) / 4.0)};
}

// Largest difference relative to the pixel's own scale: L_c by max(|a|, |b|, 1e-3 max L), T_c
// absolute.
double maxDifference(const Image& a, const Image& b) {
  float peak = 0;
  for (size_t i = 0; i < b.pixels.size(); ++i) {
    if (i % 4 != 3) peak = std::max(peak, std::abs(b.pixels[i]));
  }
  double worst = 0;
  for (size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) {
    const double d = std::abs(a.pixels[i] - b.pixels[i]);
    worst = std::max(worst, i % 4 == 3 ? d : d / std::max({std::abs(a.pixels[i]), std::abs(b.pixels[i]), 1e-3f * peak}));
  }
  return worst;
}

long long samplesOf(const FramePlan& plan, const std::string& name) {
  for (const PlannedPass& p : plan.passes) {
    if (p.name == name) return p.samples_per_pixel;
  }
  return -1;
}

bool allocated(const Renderer& r, const std::string& name) {
  const std::vector<std::string> names = sky::testing::allocatedTextures(r);
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST_F(CloudReprojectionTest, PlanMarchesOnePixelInNAndOnlyReprojectionAllocatesHistory) {
  Renderer& r = renderer();
  Scene s = staticScene(0);
  s.width = 17;  // blocks that do not divide the image
  s.height = 9;
  r.setScene(s);
  const long long full = samplesOf(r.plan(), "cloud_march");
  ASSERT_GT(full, 0);
  EXPECT_FALSE(r.plan().has("cloud_reprojection"));
  r.renderFrame();
  EXPECT_FALSE(allocated(r, "cloud_history")) << "reprojection off allocates no history";
  EXPECT_FALSE(allocated(r, "cloud_blue_noise")) << "the full-resolution march samples step midpoints";
  for (const int n : {1, 4, 16}) {
    s.clouds.quality.reprojection = true;
    s.clouds.quality.reprojection_pixels = n;
    r.setScene(s);
    const FramePlan& plan = r.plan();
    std::printf("reprojection 1/%-2d: cloud_march %lld samples per pixel (full %lld), plan:\n%s\n", n,
                samplesOf(plan, "cloud_march"), full, n == 16 ? plan.toJson().c_str() : "(as above)");
    EXPECT_EQ(samplesOf(plan, "cloud_march"), (full + n - 1) / n);
    EXPECT_EQ(samplesOf(plan, "cloud_reprojection"), 0);
    // The resolve runs after the march and before the composite.
    std::vector<std::string> order;
    for (const PlannedPass& p : plan.passes) order.push_back(p.name);
    const auto march = std::find(order.begin(), order.end(), "cloud_march");
    ASSERT_NE(march, order.end());
    ASSERT_NE(march + 1, order.end());
    EXPECT_EQ(*(march + 1), "cloud_reprojection");
    EXPECT_EQ(*(march + 2), "sky");
    r.renderFrame();
    EXPECT_TRUE(allocated(r, "cloud_history"));
    EXPECT_TRUE(allocated(r, "cloud_blue_noise"));
    const Image layer = r.readCloudLayer();
    EXPECT_EQ(layer.width, 17);  // the resolved layer is full resolution
    EXPECT_EQ(layer.height, 9);
  }
  s.clouds.quality.reprojection = false;
  r.setScene(s);
  r.renderFrame();
  EXPECT_FALSE(allocated(r, "cloud_history")) << "turning reprojection off releases the history";
  EXPECT_FALSE(allocated(r, "cloud_blue_noise"));
  EXPECT_EQ(r.readCloudLayer().width, 17);
}

// Without jitter every sample of a pixel is the same march, so the resolved layer after N
// frames (each pixel marched once) and after 2N frames (the mean of two equal samples) is the
// full-resolution march.
TEST_F(CloudReprojectionTest, StaticCameraWithoutJitterEqualsTheFullResolutionMarch) {
  const Image full = render(staticScene(0), 1, false);
  for (const int n : {1, 4, 16}) {
    const Image before = render(staticScene(n), n - 1, false);
    const Image after = render(staticScene(n), 1, false);  // same scene: the history goes on
    const Image twice = render(staticScene(n), n, false);
    const double d_before = maxDifference(before, full), d_n = maxDifference(after, full),
                 d_2n = maxDifference(twice, full);
    std::printf("no jitter, 1/%-2d: max difference to the full-resolution march after %d frames %.3e, "
                "%d frames %.3e, %d frames %.3e\n", n, n - 1, d_before, n, d_n, 2 * n, d_2n);
    EXPECT_LT(d_n, 1e-5);
    EXPECT_LT(d_2n, 1e-5);
    if (n > 1) {
      EXPECT_GT(d_before, 1e-2) << "a pixel not yet marched is upsampled, not exact";
    }
  }
}

// The compute pass and the equirect projection go through the same block pixel and jitter:
// after N frames the layer is their full-resolution march (compute against fragment to the
// fragment/compute agreement of cloud_march_test, 1e-4).
TEST_F(CloudReprojectionTest, ComputePassAndEquirectConvergeToTheFullResolutionMarch) {
  Scene s = staticScene(0);
  const Image fragment = render(s, 1);
  s.clouds.quality.pass = CloudPass::Compute;
  s.clouds.quality.reprojection = true;
  const double d_compute = maxDifference(render(s, 16), fragment);
  Scene e = staticScene(0);
  e.camera.projection = Projection::Equirect;
  e.width = 128;
  e.height = 64;
  const Image equirect = render(e, 1);
  e.clouds.quality.reprojection = true;
  const double d_equirect = maxDifference(render(e, 16), equirect);
  std::printf("1/16 after 16 frames: compute pass vs fragment full resolution %.3e; equirect %.3e\n", d_compute,
              d_equirect);
  EXPECT_LT(d_compute, 1e-4);
  EXPECT_LT(d_equirect, 1e-5);
}

// With jitter each pixel's first sample (k = 0) is the step midpoint, the full-resolution
// march's own: after N frames the layer equals that march; from then on the pixels' running
// means of blue-noise/golden-ratio offsets converge past it towards the integral. Measured
// against a converged high-step march (512 view steps, 4 frames of reprojection 1/1: the
// midpoint and 3 jittered samples averaged; the same light steps).
TEST_F(CloudReprojectionTest, StaticCameraWithJitterConvergesBeyondOneFullResolutionFrame) {
  Scene ref_scene = staticScene(1);
  ref_scene.clouds.quality.steps = 512;
  const Image reference = render(ref_scene, 4);
  const Image full = render(staticScene(0), 1);
  const CloudError e_full = cloudError(full, reference);
  std::printf("full-resolution march, 1 frame (%d steps): L_c error %.4f, T_c error %.5f\n",
              staticScene(0).clouds.quality.steps, e_full.radiance, e_full.transmittance);
  for (const int n : {1, 4, 16}) {
    const int frames[] = {1, 4, 16, 32, 64};
    std::vector<CloudError> errors;
    int done = 0;
    render(staticScene(0), 1);  // releases the history
    for (const int f : frames) {
      const Image layer = render(staticScene(n), f - done);
      done = f;
      errors.push_back(cloudError(layer, reference));
      std::printf("reprojection 1/%-2d after %2d frames: L_c error %.4f (%.2fx the full-resolution frame), "
                  "T_c error %.5f\n", n, f, errors.back().radiance, errors.back().radiance / e_full.radiance,
                  errors.back().transmittance);
      if (f == n) {
        EXPECT_LT(maxDifference(layer, full), 1e-5) << "N frames: the full-resolution march itself";
      }
    }
    // Falls over the frames the issue names (1, 4, 16, 32; 64 is printed) while the pixels'
    // means still grow: past 8 N frames each pixel holds the cap of 8 samples (an exponential
    // average from there) and the error levels off at the remaining bias.
    for (size_t i = 1; i < 4; ++i) {
      if (frames[i] > kCloudHistoryMaxSamples * n) continue;
      EXPECT_LT(errors[i].radiance, errors[i - 1].radiance) << "1/" << n << " after " << frames[i] << " frames";
    }
    if (n == 16) {
      EXPECT_LE(errors[2].radiance, 1.5 * e_full.radiance) << "the issue's target after 16 frames";
    }
    EXPECT_LT(errors[3].radiance, e_full.radiance) << "1/" << n << ", 32 frames: better than one full frame";
  }
}

// A sun change resets the history: N frames later the layer is the full-resolution march of
// the new sun (no old-sun samples in the means). A cloud field's parameter does the same.
TEST_F(CloudReprojectionTest, SunAndCloudChangesResetTheHistory) {
  render(staticScene(16), 32);
  Scene s = staticScene(16);
  s.sun.zenith_deg = 60;
  const Image after_sun = render(s, 16);
  s.clouds.coverage = 0.45;
  const Image after_coverage = render(s, 16);
  // The full-resolution references last: a frame without reprojection releases the history.
  Scene full = s;
  full.clouds.quality.reprojection = false;
  const double d_coverage = maxDifference(after_coverage, render(full, 1));
  full.clouds.coverage = staticScene(16).clouds.coverage;
  const double d_sun = maxDifference(after_sun, render(full, 1));
  std::printf("history reset: after a sun change + 16 frames max difference %.3e; after a coverage change %.3e\n",
              d_sun, d_coverage);
  EXPECT_LT(d_sun, 1e-5);
  EXPECT_LT(d_coverage, 1e-5);
}

// A turned camera (5 deg of heading) and a moved field (offset 600 m, as flying does) reproject
// the history: the resolved frame right after the move is closer to that view's march than the
// stale history (ghosting) and than the upsampled fresh samples alone (no history).
TEST_F(CloudReprojectionTest, MovedCameraAndFieldRejectAndClampTheHistory) {
  struct Move {
    const char* name;
    void (*apply)(Scene&);
  };
  const Move moves[] = {
      {"heading +5 deg", [](Scene& s) { s.camera.heading_deg += 5; }},
      {"pitch -3 deg, fov 80 -> 76", [](Scene& s) { s.camera.pitch_deg -= 3; s.camera.fov_deg = 76; }},
      {"field offset 600 m", [](Scene& s) { s.clouds.offset_m[0] += 600 * 0.766; s.clouds.offset_m[1] += 600 * 0.643; }},
      {"wind 20 m/s for 30 s", [](Scene& s) { s.clouds.wind_mps[0] = 20; s.clouds.time_s += 30; }},
  };
  for (const Move& m : moves) {
    render(staticScene(0), 1);  // releases the history: every case starts from a reset
    const Image stale = render(staticScene(16), 32);
    Scene moved = staticScene(16);
    m.apply(moved);
    const Image resolved = render(moved, 1);
    Scene full = moved;
    full.clouds.quality.reprojection = false;
    const Image truth = render(full, 1);
    const Image upsampled = render(moved, 1);  // after the full-resolution frame: no history
    const CloudError e = cloudError(resolved, truth), e_stale = cloudError(stale, truth),
                     e_up = cloudError(upsampled, truth);
    std::printf("%-26s L_c error: reprojected %.4f, stale history %.4f, upsampled only %.4f; T_c %.5f / %.5f / %.5f\n",
                m.name, e.radiance, e_stale.radiance, e_up.radiance, e.transmittance, e_stale.transmittance,
                e_up.transmittance);
    // Bounded by both alternatives: keeping the stale history (ghosting) and dropping it.
    EXPECT_LT(e.radiance, std::min(e_stale.radiance, e_up.radiance)) << m.name;
    EXPECT_LT(e.transmittance, e_up.transmittance) << m.name;
    EXPECT_LT(e.transmittance, e_stale.transmittance) << m.name;
  }
}

// Wall time of the cloud passes after glFinish (the renderer's per-pass cpu_ms), at 320x180
// with the demo scene's steps (64 view, 6 light): the full-resolution march against the 1/16
// march + resolve, on a still camera after one Bayer cycle (gated: see below) and on a camera
// turning 0.5 deg per frame (every pixel reprojected, clamped and checked; printed). Each is the median of its frames after
// the warm-up; all are measured twice, interleaved, and the lower median kept (the machine's
// cores are shared with other work).
TEST_F(CloudReprojectionTest, OneInSixteenIsAtLeastEightTimesCheaperAt320x180) {
  struct Ms {
    double march = 1e30, resolve = 1e30;
  };
  auto cloudMs = [](Scene s, int warmup, int frames, double turn_deg) {
    Renderer& r = renderer();
    r.setScene(s);
    for (int f = 0; f < warmup; ++f) r.renderFrame();  // shaders, targets, a full Bayer cycle
    std::vector<double> march, resolve;
    for (int f = 0; f < frames; ++f) {
      if (turn_deg != 0) {
        s.camera.heading_deg += turn_deg;
        r.setScene(s);
      }
      double m = 0, v = 0;
      for (const PassTime& t : r.renderFrame()) {
        if (t.name == "cloud_march") m = t.cpu_ms;
        if (t.name == "cloud_reprojection") v = t.cpu_ms;
      }
      march.push_back(m);
      resolve.push_back(v);
    }
    std::sort(march.begin(), march.end());
    std::sort(resolve.begin(), resolve.end());
    return Ms{march[march.size() / 2], resolve[resolve.size() / 2]};
  };
  auto keepLower = [](Ms& kept, const Ms& m) {
    kept.march = std::min(kept.march, m.march);
    kept.resolve = std::min(kept.resolve, m.resolve);
  };
  Scene full = smallCloudScene(320, 180);
  full.clouds.quality.steps = 64;
  full.clouds.quality.light_steps = 6;
  Scene reprojected = full;
  reprojected.clouds.quality.reprojection = true;
  reprojected.clouds.quality.reprojection_pixels = 16;
  // The turning runs see the same headings (40.5 ... 42.5 deg) at both resolutions.
  Ms f, f_turning, still, turning;
  for (int round = 0; round < 2; ++round) {
    const Ms a = cloudMs(full, 1, 3, 0);
    EXPECT_EQ(a.resolve, 0.0) << "no resolve pass without reprojection";
    const Ms a_turning = cloudMs(full, 0, 5, 0.5);
    const Ms b = cloudMs(reprojected, 16, 5, 0);
    const Ms c = cloudMs(reprojected, 16, 5, 0.5);
    std::printf("round %d: full-resolution cloud_march still %.1f ms, turning %.1f ms; 1/16 still: %.1f + %.1f ms; "
                "turning: %.1f + %.1f ms\n", round, a.march, a_turning.march, b.march, b.resolve, c.march, c.resolve);
    keepLower(f, a);
    keepLower(f_turning, a_turning);
    keepLower(still, b);
    keepLower(turning, c);
  }
  const double ratio_still = f.march / (still.march + still.resolve);
  const double ratio_turning = f_turning.march / (turning.march + turning.resolve);
  std::printf("320x180, 64 x 6 steps: still camera: full-resolution cloud_march %.1f ms; 1/16: cloud_march %.1f ms + "
              "cloud_reprojection %.1f ms (%.1fx cheaper); turning 0.5 deg/frame: %.1f ms; %.1f ms + %.1f ms "
              "(%.1fx cheaper)\n", f.march, still.march, still.resolve, ratio_still, f_turning.march, turning.march,
              turning.resolve, ratio_turning);
  // The target is the steady frame. The turning ratio is printed, not gated: measured
  // 7.5-18.3x, as llvmpipe spreads the 80x45 march target over only two 64x64 tiles, so its
  // wall time follows the costlier tile's clouds as the view turns.
  // The 8x is a benchmark target (sky-bench --clouds reports it, docs/bench): wall
  // time on shared llvmpipe cores measured 6.6-17.2x here (9.2x on an idle machine), so CI gates
  // the machine-independent density samples below at 8x, and the wall time only at 4x, which
  // any reprojection that still marched every pixel (~1x) fails. ctest runs this test alone
  // (RUN_SERIAL, tests/gl/CMakeLists.txt).
  EXPECT_GE(ratio_still, 4.0);
  // The machine-independent side of the same target: density samples per full-resolution pixel
  // per frame in the two plans (the resolve pass samples no density).
  renderer().setScene(full);
  long long full_samples = 0, reprojected_samples = 0;
  for (const PlannedPass& p : renderer().plan().passes) full_samples += p.name == "cloud_march" ? p.samples_per_pixel : 0;
  renderer().setScene(reprojected);
  for (const PlannedPass& p : renderer().plan().passes)
    reprojected_samples += p.name.rfind("cloud_", 0) == 0 && p.name != "cloud_noise" && p.name != "cloud_weather"
                               ? p.samples_per_pixel
                               : 0;
  std::printf("density samples per pixel per frame: full %lld, 1/16 %lld (%.1fx fewer)\n", full_samples,
              reprojected_samples, static_cast<double>(full_samples) / static_cast<double>(reprojected_samples));
  EXPECT_GE(full_samples, 8 * reprojected_samples);
}

}  // namespace
}  // namespace sky::test
