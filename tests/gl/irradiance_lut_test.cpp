// irradiance_lut: the GPU's sky irradiance on a horizontal plane E(h, mu_s), W m^-2 nm^-1, direct
// sun excluded (irradiance_lut.comp: the sky radiance marched over the upper hemisphere, n^2
// directions dense at the horizon (mu = u^2) x 32 steps, its multiple scattering from the
// directional LUT, stored as ln E; the
// earlier clamped-cosine convolution of the LUT's SH was 33-136% too high at 20-40 km, where the
// light from below dominates and 10 SH cannot separate the hemispheres) against the CPU bake
// (luts/reference/irradiance_lut.h: the converged orders solver's irradiance(), 16 x 24
// Gauss-Legendre directions of its radiance) at the same texels (lut_mapping.glsl in both).
//
// Metric: relative error per texel and channel where E_ref >= 1e-4 of the LUT's largest value;
// below (night: sun > ~12 deg below the point's horizon) an absolute bound of 1e-4 of that maximum.
// Thresholds (below) are the measured errors with ~25% headroom. Sources, in the GPU pass: the
// march's 144 directions and quadratic steps; the multiple-scattering LUT's own errors
// (multiple_scattering_lut test; at the test quality it is only 8x8 texels). CPU side: the solver's
// 16 x 24 hemisphere quadrature agrees with its own stored ground irradiance to 2e-4 (sun 0 deg)
// - 1e-3 (85 deg) (docs/luts.md).
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "lut_reference_cache.h"
#include "sky/model/lut_mapping.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class IrradianceLutTest : public GlTest {};

struct Thresholds {
  double ground_median, ground_max, median, p95, max, night_abs;
};
// Test quality (8x4, multiple scattering 8x8), measured 2026-12-18 (EGL, marched irradiance, the
// mu_s map with a texel centre on the horizon, lutHorizonSplit, the sqrt altitude axis, 4 explicit
// orders): ground row median 1.5%, max 7.8%; all rows median 0.74%, p95 5.9%, max 10.4%; night
// 2.3e-7. With the
// altitude linear: ground 3.3% / 19.4% (the ground texel with the sun 6 deg below the horizon,
// E 1/200 of its value at the horizon), all rows 0.93% / 11.2% / 19.4%. Bounds: the measurement
// + 25% (night: the earlier 4.2e-3).
constexpr Thresholds kTestQuality{0.0203, 0.0963, 0.009, 0.0738, 0.130, 4.2e-3};
// Default quality (64x16, multiple scattering 32x32; SKY_LUT_TEST_QUALITY=default, a bake of
// 13 min on 2 idle cores), measured (marched irradiance, EGL, 2026-12-18) with the previous mu_s
// map (one sqrt axis, 2ea8199-era LUTs): ground row median 2.4%, max 51% (the twilight texels,
// mu_s < 0); all rows median 5.4%, p95 7.3%, max 51%; night 2.9e-5 of the largest E. Bounds: that
// measurement + 25%; not re-measured with the current map (the run takes ~90 min on this machine).
constexpr Thresholds kDefaultQuality{0.030, 0.64, 0.067, 0.091, 0.64, 3.7e-5};

TEST_F(IrradianceLutTest, MatchesTheReferenceBakeTexelByTexel) {
  const LutTestSpec spec = lutTestSpec();
  const Thresholds& limit = spec.default_quality ? kDefaultQuality : kTestQuality;
  Scene scene;
  scene.width = scene.height = 4;
  scene.sky.multiple_scattering = MultipleScatteringModel::Directional;
  scene.sky.quality = spec.gpu;
  Renderer renderer(glContext());
  renderer.setScene(scene);
  ASSERT_TRUE(renderer.plan().has("irradiance_lut"));
  renderer.renderFrame();
  const int w = spec.gpu.irradiance_width, h = spec.gpu.irradiance_height;
  const std::vector<float> px = decodeLogLut(readLutTexture(sky::testing::lutTexture(renderer, "irradiance_lut"), w, h));

  const ref::Atmosphere atm = loadChannelAtmosphere(scene.atmosphere.preset, "");
  const LutReference ref_luts = lutReference(atm, spec);
  const ref::LutImage& want = ref_luts.irradiance;
  ASSERT_EQ(want.width, w);
  ASSERT_EQ(want.height, h);
  double e_max = 0;
  for (double v : want.values) e_max = std::max(e_max, v);
  std::vector<double> rel, rel_ground;  // all texels; the ground row (h = 0), where the ground shading reads
  double night_abs = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double got = px[(static_cast<size_t>(y) * w + x) * 4 + c];
        ASSERT_TRUE(std::isfinite(got)) << "texel " << x << "," << y;
        const double e = want.at(x, y, c);
        if (std::getenv("SKY_LUT_TEST_VERBOSE") && c == 1) {
          const model::lut::vec2 hm = model::lut::irradianceHMuSFromUv(atm.bottom_radius_m, atm.top_radius_m,
                                                                   {(x + 0.5) / w, (y + 0.5) / h}, {w, h});
          std::printf("  texel %d,%d h %.0f m mu_s %+.4f: 550 nm gpu %.5g ref %.5g\n", x, y, hm.x, hm.y, got, e);
        }
        if (e < 1e-4 * e_max) {
          night_abs = std::max(night_abs, std::abs(got - e) / e_max);
          continue;
        }
        rel.push_back(std::abs(got - e) / e);
        if (y == 0) rel_ground.push_back(rel.back());
      }
    }
  }
  // Diagnostic: where the irradiance texels coincide with multiple-scattering texels, the irradiance
  // that the degree-3 SH of the *reference* field gives (shIrradianceUp's formula), i.e. the error
  // of the representation alone, without the GPU field's errors.
  const int n_ms = spec.gpu.multiple_scattering_size;
  if (n_ms == w) {
    const ref::LutImage& ms = ref_luts.multiple_scattering;
    for (int y = 0; y < h; ++y) {
      if (y * (n_ms - 1) % (h - 1) != 0) continue;
      const int y_ms = y * (n_ms - 1) / (h - 1);
      double worst = 0;
      for (int x = 0; x < w; ++x) {
        const double e = want.at(x, y, 1);
        if (e < 1e-4 * e_max) continue;
        const double e_sh = atm.solar_irradiance[1] *
                            std::max(3.14159265358979 * 0.28209479177387814 * ms.at(x, y_ms, 0 * 3 + 1) +
                                         2.0943951023931953 * 0.4886025119029199 * ms.at(x, y_ms, 1 * 3 + 1) +
                                         0.7853981633974483 * 0.6307831305050401 * ms.at(x, y_ms, 3 * 3 + 1),
                                     0.0);
        worst = std::max(worst, std::abs(e_sh - e) / e);
      }
      std::printf("  row %d: degree-3 SH of the reference field gives E within %.1f%% (550 nm, max over mu_s)\n", y,
                  100 * worst);
    }
  }
  std::printf("irradiance_lut %dx%d (%s quality, reference %s)\n", w, h, spec.default_quality ? "default" : "test",
              ref_luts.from_cache ? "from the cache" : "baked now");
  const ErrorStats s = summarizeErrors(rel);
  printErrors("  E (day and twilight texels x channels)", s);
  const ErrorStats g = summarizeErrors(rel_ground);
  printErrors("  E at the ground row (h = 0)", g);
  std::printf("  night texels: max |E_gpu - E_ref| = %.2e of the largest E\n", night_abs);
  EXPECT_GE(s.count, static_cast<size_t>(w * h));  // the top row sees no sky: E = 0 there
  EXPECT_LT(g.median, limit.ground_median);
  EXPECT_LT(g.max, limit.ground_max);
  EXPECT_LT(s.median, limit.median);
  EXPECT_LT(s.p95, limit.p95);
  EXPECT_LT(s.max, limit.max);
  EXPECT_LT(night_abs, limit.night_abs);
}

}  // namespace
}  // namespace sky::test
