// cloud_march against the CPU reference (luts/reference/cloud_*, docs/clouds.md): the noise
// volumes texel by texel, and the single-scattering cloud layer pixel by pixel against the
// reference's single-scattering image of the same scene (exact transmittances), in physical
// units. Issue 5's gate: relative RMSE <= 2% where the cloud is visible, at about 160x90.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "cloud_layer_error.h"
#include "cloud_reference_cache.h"
#include "cloud_reference_scenes.h"
#include "reference/cloud_scene.h"
#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "reference/cloud_noise.h"
#include "sky/image.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

// The checked configuration (cloud_reference_scenes.h), with the GPU quality the gate needs:
// measured on the high-sun scene (EGL, llvmpipe), relative RMSE 11.9% at the default 64 x 6 steps,
// 2.4% at 192 x 16, 1.72% at 512 x 48 (mean signed +8.6%, +1.7%, +1.2%: the light march's far
// steps err on tau at random, and e^-tau is convex, so T_sun comes out high on average;
// docs/clouds_gpu.md, light march).
Scene singleScatteringScene(int width, int height) {
  Scene s = singleScatteringCloudScene(width, height);
  s.clouds.quality.steps = 512;
  s.clouds.quality.light_steps = 48;
  return s;
}

class CloudMarchReferenceTest : public GlTest {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(glContext()); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static Renderer& renderer() { return *renderer_; }

 private:
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> CloudMarchReferenceTest::renderer_;

struct VolumeDiff {
  double max_abs = 0, max_rel = 0;  // rel: over texels with |ref| > 1e-3
  size_t count = 0;
};

// Every GPU texel against the CPU bake at the same texel centre. Both evaluate the same
// functions (float against double); the GPU stores 16F, which rounds by at most 2^-11 relative
// (2^-25 absolute below 2^-14).
template <typename At>
VolumeDiff compareVolume(const sky::testing::VolumeImage& gpu, int channels, At ref_at) {
  VolumeDiff d;
  for (int z = 0; z < gpu.depth; ++z) {
    for (int y = 0; y < gpu.height; ++y) {
      for (int x = 0; x < gpu.width; ++x) {
        for (int c = 0; c < channels; ++c) {
          const double g = gpu.at(x, y, z, c), r = ref_at(x, y, z, c);
          const double e = std::abs(g - r);
          d.max_abs = std::max(d.max_abs, e);
          if (std::abs(r) > 1e-3) d.max_rel = std::max(d.max_rel, e / std::abs(r));
          ++d.count;
        }
      }
    }
  }
  return d;
}

TEST_F(CloudMarchReferenceTest, NoiseVolumesMatchTheCpuBakeTexelByTexel) {
  Scene s = smallCloudScene(8, 4);
  renderer().setScene(s);
  renderer().renderFrame();
  const auto start = std::chrono::steady_clock::now();
  const ref::clouds::CloudVolumes cpu = ref::clouds::bakeCloudVolumes(static_cast<std::uint32_t>(s.clouds.seed), 0);
  std::printf("CPU bake of the four volumes: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());

  struct Case {
    const char* name;
    VolumeDiff diff;
  };
  const sky::testing::VolumeImage base = sky::testing::readCloudVolume(renderer(), "cloud_base_noise");
  const sky::testing::VolumeImage detail = sky::testing::readCloudVolume(renderer(), "cloud_detail_noise");
  const sky::testing::VolumeImage curl = sky::testing::readCloudVolume(renderer(), "cloud_curl_noise");
  const sky::testing::VolumeImage weather = sky::testing::readCloudVolume(renderer(), "cloud_weather");
  ASSERT_EQ(base.width, cpu.base.n);
  ASSERT_EQ(detail.width, cpu.detail.n);
  ASSERT_EQ(curl.width, cpu.curl.n);
  ASSERT_EQ(weather.width, cpu.weather.n);
  const Case cases[] = {
      {"cloud_base_noise", compareVolume(base, 1, [&](int x, int y, int z, int c) { return cpu.base.texel(x, y, z, c); })},
      {"cloud_detail_noise", compareVolume(detail, 1, [&](int x, int y, int z, int c) { return cpu.detail.texel(x, y, z, c); })},
      {"cloud_curl_noise", compareVolume(curl, 2, [&](int x, int y, int, int c) { return cpu.curl.texel(x, y, c); })},
      {"cloud_weather", compareVolume(weather, 3, [&](int x, int y, int, int c) { return cpu.weather.texel(x, y, c); })},
  };
  for (const Case& c : cases) {
    std::printf("%-20s %9zu values: max |gpu - cpu| %.3e, max relative (|cpu| > 1e-3) %.3e\n", c.name, c.diff.count,
                c.diff.max_abs, c.diff.max_rel);
    // The 16F store: llvmpipe converts by truncation (measured: errors reach one ulp, not half),
    // so a texel may lose up to 2^-10 of its value, and values below 1 up to 2^-11 absolute;
    // float evaluation adds ~1e-6. 5% headroom on both.
    EXPECT_LT(c.diff.max_rel, 1.05 * std::ldexp(1.0, -10)) << c.name;
    EXPECT_LT(c.diff.max_abs, 1.05 * std::ldexp(1.0, -11)) << c.name;
  }
}

// Renders the scene's cloud layer and compares it with the cached reference image; prints the
// error over every cloudy pixel and over rays rising at least 5 / 10 / 20 deg.
CloudLayerError singleScatteringError(Renderer& renderer, const Scene& s, const std::string& name) {
  renderer.setScene(s);
  const auto start = std::chrono::steady_clock::now();
  renderer.renderFrame();
  const double gpu_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Image gpu = renderer.readCloudLayer();
  EXPECT_EQ(gpu.width, s.width);
  EXPECT_EQ(gpu.height, s.height);
  EXPECT_TRUE(finiteNonNegative(gpu));
  bool rendered_now = false;
  const ref::CloudImage ref = cloudReferenceImage(s, singleScatteringReferenceOptions(), name, &rendered_now);
  const CloudLayerError e = cloudLayerError(gpu, ref, s);
  std::printf("%s: %dx%d, %d cloudy pixels (reference T_c <= 0.95), GPU %d steps x %d light steps (%.1f s):\n"
              "  relative RMSE of L_c %.2f%% (reference's own noise %.2f%%), mean signed %+.2f%%, RMSE of T_c %.4f;\n"
              "  reference %.1f s (%s)\n",
              name.c_str(), s.width, s.height, e.cloudy, s.clouds.quality.steps, s.clouds.quality.light_steps, gpu_s,
              100 * e.rmse_rel, 100 * e.ref_noise_rel, 100 * e.mean_signed, e.t_rmse, ref.seconds,
              rendered_now ? "rendered now" : "from the cache");
  for (double elev : {5.0, 10.0, 20.0}) {
    const CloudLayerError es = cloudLayerError(gpu, ref, s, elev);
    std::printf("  rays rising >= %2.0f deg: %5d cloudy pixels, relative RMSE %.2f%%, mean signed %+.2f%%\n", elev,
                es.cloudy, 100 * es.rmse_rel, 100 * es.mean_signed);
  }
  if (const char* dump = std::getenv("SKY_CLOUD_TEST_DUMP")) {  // diagnostics: both layers as EXR
    Image r;
    r.width = ref.width, r.height = ref.height, r.channels = 4;
    r.pixels.resize(static_cast<size_t>(r.width) * r.height * 4);
    for (size_t p = 0; p < static_cast<size_t>(r.width) * r.height; ++p) {
      for (int c = 0; c < 3; ++c) r.pixels[p * 4 + c] = static_cast<float>(ref.radiance[p * 3 + c]);
      r.pixels[p * 4 + 3] = static_cast<float>(ref.transmittance[p]);
    }
    writeImageFile(std::string(dump) + "-" + name + "-ref.exr", r);
    writeImageFile(std::string(dump) + "-" + name + "-gpu.exr", gpu);
  }
  EXPECT_GT(e.cloudy, s.width * s.height / 10) << name << ": the scene must show clouds";
  EXPECT_LT(e.ref_noise_rel, 0.005) << name << ": the reference must be much finer than the gate";
  EXPECT_LT(e.t_rmse, 0.01) << name;
  return e;
}

// Issue 5's gate on the high-sun scene: relative RMSE <= 2% where the cloud is visible.
TEST_F(CloudMarchReferenceTest, SingleScatteringMatchesTheReferenceImage) {
  const CloudLayerError e = singleScatteringError(renderer(), singleScatteringScene(160, 90), "clouds-single-160x90");
  EXPECT_LE(e.rmse_rel, 0.02);
}

// The low sun with rays to the horizon, where the march's steps grow to hundreds of metres:
// reported (docs/clouds.md), bounded at 1.5x the measurement so a broken march still fails.
TEST_F(CloudMarchReferenceTest, SingleScatteringAtLowSunIsReported) {
  Scene s = singleScatteringScene(160, 90);
  const Scene low = singleScatteringCloudScene(160, 90, true);
  s.sun = low.sun;
  s.camera = low.camera;
  const CloudLayerError e = singleScatteringError(renderer(), s, "clouds-single-low-sun-160x90");
  EXPECT_LE(e.rmse_rel, 0.06);  // measured 4.2% (2.4% on rays rising >= 5 deg)
}

}  // namespace
}  // namespace sky::test
