// sky_view_lut: the GPU's in-scattered radiance towards the camera per view direction
// (sky_view_lut.comp: no sun disc; the ground seen through the ray) against the CPU bake
// (luts/reference/sky_view_lut.h: the converged orders solver's radiance minus T x the ground's
// radiance, exact) at the same texels (skyViewZenithAzimuthFromUv in both), for three cameras and
// suns: day near the ground, low sun at 1 km, and twilight at 10 km (sun below its horizon).
//
// Metric: relative error per texel and channel where L_ref >= 1e-4 of the LUT's largest value,
// an absolute bound of 1e-4 of it below. Thresholds (below) are the measured errors
// (docs/luts.md) with ~25% headroom, per case. Sources, in the GPU pass: 40 quadratically spaced
// midpoint steps per ray (long grazing rays through the aerosol layer), the multiple-scattering
// source from the degree-3 SH LUT (multiple_scattering_lut test) and its bilinear lookup, the
// transmittance LUT's lookups of the sun; near the horizon, float geometry (theta_h from
// acos(cos_beta) with cos_beta ~ 1 - 1e-5 at 100 m) against rays a few microradians from
// grazing. CPU side: exact to the solver's convergence (< 1e-3).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "lut_reference_cache.h"
#include "reference/single_scattering.h"
#include "reference/sky_view_lut.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class SkyViewLutTest : public GlTest {};

struct Thresholds {
  double median, p95, max, low_abs;
};
// One per case of lutTestSpec().sky_views.
// Test quality (48x28: azimuth 0-180 deg from the sun, multiple scattering 8x8), measured
// 2026-12-25 (EGL; OSMesa the same) with the folded sky-view map, 40 steps, the horizon-split maps,
// the sky-view rows texel-centred per half and the multiple-scattering LUT's sqrt altitude axis:
// 100 m / 30 deg median 0.45%, p95 1.26%, max 1.47%; 1 km / 80 deg 3.21%, 8.86%, 10.2%; 10 km /
// 94 deg (twilight) 9.98%, 32.5%, 35.8% (with 48 columns over the full turn and 30 steps,
// 2026-12-18: 0.47 / 1.6 / 2.0%, 3.4 / 8.9 / 10.4%, 10.5 / 33 / 37%; 6.7%, 26%, 31% in twilight
// with the altitude linear: 8 rows of the sqrt axis put 4.9 and 11 km around the camera, the
// linear ones 8.6 and 17 km; 325%, 576%, 923% before the twilight LUTs); below 1e-4 of the max: 0.
// At this size the multiple-scattering LUT has 4 texels on the day side (mu_s 0, 0.11, 0.44, 1 at
// the ground), and the sun at mu_s 0.17 of the 1 km / 80 deg case falls in its widest gap; at the
// default size (16 day texels, 32 rows) SkyAccuracyTest's day sky is 0.12 / 0.28 / 1.03%. Bounds:
// measured x 1.25.
constexpr Thresholds kTestQuality[3] = {{0.0056, 0.0158, 0.0184, 1e-4}, {0.0401, 0.111, 0.128, 1e-4}, {0.125, 0.406, 0.448, 1e-4}};
// Default quality (SKY_LUT_TEST_QUALITY=default, not in ctest; multiple scattering 32x32),
// measured at the sky-view LUT's size of then, 192x108 over the full turn at 30 steps, before the
// twilight LUTs and the sqrt altitude axis: 0.35%, 1.6%, 2.4%; 0.69%, 2.4%, 3.5%; twilight 23.7%,
// 35.2%, 36.6%; not re-measured at 96x144.
constexpr Thresholds kDefaultQuality[3] = {{0.0044, 0.021, 0.030, 1e-4}, {0.0087, 0.031, 0.044, 1e-4}, {0.30, 0.44, 0.46, 1e-4}};

TEST_F(SkyViewLutTest, MatchesTheReferenceBakeTexelByTexel) {
  const LutTestSpec spec = lutTestSpec();
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const LutReference ref_luts = lutReference(atm, spec);
  ASSERT_EQ(ref_luts.sky_view.size(), spec.sky_views.size());
  ASSERT_EQ(spec.sky_views.size(), 3u);
  Renderer renderer(glContext());
  const int w = spec.gpu.sky_view_width, h = spec.gpu.sky_view_height;
  for (size_t i = 0; i < spec.sky_views.size(); ++i) {
    const SkyViewCase& sc = spec.sky_views[i];
    const Thresholds& limit = spec.default_quality ? kDefaultQuality[i] : kTestQuality[i];
    Scene scene;
    scene.width = scene.height = 4;
    scene.sky.method = SkyMethod::Lut;
    scene.sky.multiple_scattering = MultipleScatteringModel::Directional;
    scene.sky.quality = spec.gpu;
    scene.camera.altitude_m = sc.altitude_m;
    scene.sun.zenith_deg = sc.sun_zenith_deg;
    renderer.setScene(scene);
    ASSERT_TRUE(renderer.plan().has("sky_view_lut"));
    renderer.renderFrame();
    const std::vector<float> px = readLutTexture(sky::testing::lutTexture(renderer, "sky_view_lut"), w, h);
    const ref::LutImage& want = ref_luts.sky_view[i];
    ASSERT_EQ(want.width, w);
    ASSERT_EQ(want.height, h);
    double l_max = 0;
    for (double v : want.values) l_max = std::max(l_max, v);
    std::vector<double> rel;
    double low_abs = 0;
    int worst_x = 0, worst_y = 0;
    double worst = -1;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 3; ++c) {
          const double got = px[(static_cast<size_t>(y) * w + x) * 4 + c];
          ASSERT_TRUE(std::isfinite(got)) << "texel " << x << "," << y;
          const double l = want.at(x, y, c);
          if (l < 1e-4 * l_max) {
            low_abs = std::max(low_abs, std::abs(got - l) / l_max);
            continue;
          }
          rel.push_back(std::abs(got - l) / l);
          if (rel.back() > worst) {
            worst = rel.back();
            worst_x = x;
            worst_y = y;
          }
        }
      }
    }
    std::printf("sky_view_lut %dx%d, camera %.0f m, sun zenith %.0f deg (%s quality, reference %s)\n", w, h,
                sc.altitude_m, sc.sun_zenith_deg, spec.default_quality ? "default" : "test",
                ref_luts.from_cache ? "from the cache" : "baked now");
    const ErrorStats s = summarizeErrors(rel);
    printErrors("  L (texels x channels)", s);
    std::printf("  worst at texel (%d, %d); below 1e-4 of the max: max |dL| = %.2e of the max\n", worst_x, worst_y,
                low_abs);
    EXPECT_GE(s.count, static_cast<size_t>(w * h * 3 / 2)) << "case " << i;
    EXPECT_LT(s.median, limit.median) << "case " << i;
    EXPECT_LT(s.p95, limit.p95) << "case " << i;
    EXPECT_LT(s.max, limit.max) << "case " << i;
    EXPECT_LT(low_abs, limit.low_abs) << "case " << i;
  }
}

}  // namespace
}  // namespace sky::test
