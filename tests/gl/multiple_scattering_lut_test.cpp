// multiple_scattering_lut (directional model): the GPU's SH coefficients c_k(h, mu_s) of the radiance
// of all orders arriving at a point (directional_ms_lut.comp + directional_ms_tail.comp, `total`)
// against the CPU bake (luts/reference/multiple_scattering_lut.h: the converged orders solver's
// radiance projected on the same basis by a finer quadrature) at the same texels (lut_mapping.glsl
// compiled in both).
//
// Metric: per texel and channel, the relative L2 error of the coefficient vector,
// |c_gpu - c_ref| / |c_ref| (by Parseval the relative L2 error over the sphere of the degree-3
// field the viewer's source is made from); single coefficients cross zero, so no per-coefficient
// ratio. Texels whose field is below 1e-4 of the LUT's largest (the sun > ~12 deg below the
// horizon of the point: the night side) are held to an absolute bound of 1e-4 of that maximum.
//
// Thresholds (THRESHOLDS below) are the measured errors (docs/luts.md) with ~25% headroom. Their
// sources, all in the GPU pass: (1) order 1 from 16 cosines x `sqrt_directions` azimuths (6) with
// 24 midpoint steps per ray: the Mie aureole (Cornette-Shanks g = 0.8) and the horizon are
// under-resolved, so the projection aliases; (2) orders >= 2 sourced from the degree-3 SH of the
// previous order (the Mie phase's forward peak needs far higher degree), with 16 steps x 4
// azimuths, and bilinear lookups of an 8 x 8 LUT at the test size; (3) orders above 3 as a
// geometric tail with one global ratio. The CPU side: 2 x 8 cosines x 12 azimuths, 2.1e-4 of c_0
// against 2 x 32 x 48 at the ground under a zenith sun (docs/luts.md); solver residual 8.6e-5.
#include <cmath>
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

class MultipleScatteringLutTest : public GlTest {};

struct Thresholds {
  double day_median, day_max, median, p95, max, night_abs;
};
// Measured (docs/luts.md) + headroom; default quality = SKY_LUT_TEST_QUALITY=default.
// Test quality (8x8), measured 2026-12-18 (EGL and OSMesa) with the sqrt altitude axis and 4
// explicit orders: sun above the horizontal median 1.1%, max 15.0%; with twilight texels median
// 2.1%, p95 18%, max 46%
// (worst at 31 km, mu_s -0.098, 440 nm, the sun below the point's horizon); night 4.8e-5. With the
// altitude linear: 2.3% / 12.9%; 4.1% / 24% / 113% (34 km, mu_s -0.16); night 2.6e-6. Bounds:
// measured x 1.25 (night: the earlier 5.5e-4).
// The day median doubled (from 0.99%) when the GPU's order-1 cosines became clustered at the
// horizon (v^2 on two panels per side, directional_ms_lut.comp) and the mu_s axis was split at the
// point's horizon (half the texels in its shadow): the bake still projects with plain 2 x 8
// Gauss-Legendre cosines, so the two quadratures of the horizon's jump now differ; the twilight
// p95 and max fell from 49% and 264%.
constexpr Thresholds kTestQuality{0.0139, 0.186, 0.027, 0.225, 0.574, 5.5e-4};
// Default quality (32x32; SKY_LUT_TEST_QUALITY=default, not in ctest), measured with the altitude
// linear: sun above the horizontal median 0.35%, max 15.1% (h 0,
// mu_s 0.084); with twilight texels median 0.40%, p95 4.0%, max 15.1%; night 6.5e-6.
constexpr Thresholds kDefaultQuality{0.0045, 0.19, 0.005, 0.05, 0.19, 8.2e-6};

TEST_F(MultipleScatteringLutTest, DirectionalShMatchesTheReferenceBakeTexelByTexel) {
  const LutTestSpec spec = lutTestSpec();
  const Thresholds& limit = spec.default_quality ? kDefaultQuality : kTestQuality;
  Scene scene;
  scene.width = scene.height = 4;
  scene.sky.multiple_scattering = MultipleScatteringModel::Directional;
  scene.sky.quality = spec.gpu;
  Renderer renderer(glContext());
  renderer.setScene(scene);
  ASSERT_TRUE(renderer.plan().has("multiple_scattering_lut"));
  renderer.renderFrame();
  const int n = spec.gpu.multiple_scattering_size, nk = ref::kShCoefficients;
  const std::vector<float> px =
      decodeShLut(readLutTexture(sky::testing::lutTexture(renderer, "multiple_scattering_lut"), n, n, nk), n, n, nk);

  const ref::Atmosphere atm = loadChannelAtmosphere(scene.atmosphere.preset, "");
  const LutReference ref_luts = lutReference(atm, spec);
  const ref::LutImage& want = ref_luts.multiple_scattering;
  ASSERT_EQ(want.width, n);
  ASSERT_EQ(want.channels, nk * 3);
  double c0_max = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) c0_max = std::max(c0_max, want.at(x, y, c));
  std::vector<double> rel, rel_c0, rel_day;  // rel_day: sun above the horizontal
  double night_abs = 0, worst = -1;
  model::lut::vec2 worst_hm(0.0);
  int worst_c = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      for (int c = 0; c < 3; ++c) {
        double norm2 = 0, err2 = 0, err_max = 0;
        for (int k = 0; k < nk; ++k) {
          const double got = px[((static_cast<size_t>(k) * n + y) * n + x) * 4 + c];
          ASSERT_TRUE(std::isfinite(got)) << "texel " << x << "," << y << " k " << k;
          const double w = want.at(x, y, k * 3 + c);
          norm2 += w * w;
          err2 += (got - w) * (got - w);
          err_max = std::max(err_max, std::abs(got - w));
        }
        const double c0 = want.at(x, y, c);
        if (c0 < 1e-4 * c0_max) {
          night_abs = std::max(night_abs, err_max / c0_max);
          continue;
        }
        rel.push_back(std::sqrt(err2 / norm2));
        if (rel.back() > worst) {
          worst = rel.back();
          worst_hm = model::lut::multipleScatteringHMuSFromUv(atm.bottom_radius_m, atm.top_radius_m,
                                                            {(x + 0.5) / n, (y + 0.5) / n}, {n, n});
          worst_c = c;
        }
        const double mu_s = model::lut::multipleScatteringHMuSFromUv(atm.bottom_radius_m, atm.top_radius_m,
                                                                   {(x + 0.5) / n, (y + 0.5) / n}, {n, n}).y;
        if (mu_s > 0) rel_day.push_back(rel.back());
        rel_c0.push_back(std::abs(px[(static_cast<size_t>(y) * n + x) * 4 + c] - c0) / c0);
      }
    }
  }
  std::printf("multiple_scattering_lut %dx%d x %d SH (%s quality, reference %s)\n", n, n, nk,
              spec.default_quality ? "default" : "test", ref_luts.from_cache ? "from the cache" : "baked now");
  const ErrorStats s = summarizeErrors(rel);
  printErrors("  |c_gpu - c_ref| / |c_ref| (day and twilight texels x channels)", s);
  const ErrorStats d = summarizeErrors(rel_day);
  printErrors("  sun above the horizontal (mu_s > 0)", d);
  printErrors("  c_0 alone (isotropic part)", summarizeErrors(rel_c0));
  std::printf("  worst: h %.0f m, mu_s %+.4f, channel %d\n", worst_hm.x, worst_hm.y, worst_c);
  std::printf("  night texels: max |c_gpu - c_ref| = %.2e of the largest c_0\n", night_abs);
  EXPECT_GE(s.count, static_cast<size_t>(n * n * 3 / 2));
  EXPECT_LT(d.median, limit.day_median);
  EXPECT_LT(d.max, limit.day_max);
  EXPECT_LT(s.median, limit.median);
  EXPECT_LT(s.p95, limit.p95);
  EXPECT_LT(s.max, limit.max);
  EXPECT_LT(night_abs, limit.night_abs);
}

}  // namespace
}  // namespace sky::test
