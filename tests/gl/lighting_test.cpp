// The host's lighting queries (sky/lighting.h) against the CPU reference:
//  - sunLight: T_atm from the point to the sun against the reference's transmittance by
//    quadrature (luts/reference/transmittance.h), T_cloud against exp(-tau) of the reference's
//    cloud field (2 m midpoint steps along the sun ray, as tests/gl/cloud_shadow_test.cpp);
//  - skyAmbient: the irradiance on a horizontal surface and the SH coefficients against the
//    converged orders solver's radiance integrated on a 2 x 12 x 24 Gauss-Legendre sphere
//    (tests/support/reference_queries.h: lightingQueries), ground included.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "cloud_sun_depth.h"
#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "reference/cloud_scene.h"
#include "reference/transmittance.h"
#include "reference_queries.h"

namespace sky::test {
namespace {

class LightingTest : public GlTest {};

constexpr double kDeg = std::numbers::pi / 180.0;

Scene smallScene(double sun_zenith_deg) {
  Scene s;
  s.width = 16;
  s.height = 8;
  s.sun.zenith_deg = sun_zenith_deg;
  s.sun.azimuth_deg = 0;
  return s;
}

TEST_F(LightingTest, SunLightIsTheReferenceTransmittanceTimesTheCloudsExpMinusTau) {
  Scene s = smallScene(40);
  s.clouds.enabled = true;
  s.clouds.coverage = 1;
  s.clouds.extinction_per_m = 0.0005;
  s.clouds.quality.light_steps = 64;
  s.clouds.quality.steps = 8;
  Renderer r(glContext());
  r.setScene(s);
  r.renderFrame();
  const model::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const double R = atm.bottom_radius_m;
  const ref::CloudField field(ref::cloudParamsFromScene(s, R));
  const glm::dvec3 sun = {std::sin(40 * kDeg), 0.0, std::cos(40 * kDeg)};
  double worst_t = 0, worst_cloud = 0;
  for (const glm::dvec3 p : {glm::dvec3(0, 0, 300), glm::dvec3(2000, -1500, 50), glm::dvec3(-4000, 3000, 900)}) {
    const SunLight light = r.sunLight(p);
    EXPECT_NEAR(glm::length(light.direction - sun), 0.0, 1e-12);
    // The point's own zenith: the planet's centre is at (0, 0, -R).
    const glm::dvec3 c(p.x, p.y, p.z + R);
    const double rr = glm::length(c), mu_s = glm::dot(c, sun) / rr;
    const ref::Spectrum T = ref::transmittanceToTop(atm, rr, mu_s);
    for (int ch = 0; ch < 3; ++ch) {
      const double rel = std::abs(light.atmosphere_transmittance[ch] / T[static_cast<size_t>(ch)] - 1.0);
      worst_t = std::max(worst_t, rel);
      EXPECT_DOUBLE_EQ(light.irradiance[ch], atm.solar_irradiance[static_cast<size_t>(ch)] *
                                                 light.atmosphere_transmittance[ch] * light.cloud_transmittance);
    }
    const double tau =
        cloudSunOpticalDepth(field, {p.x, p.y, p.z}, {sun.x, sun.y, sun.z}, R, s.clouds.bottom_m, s.clouds.top_m);
    worst_cloud = std::max(worst_cloud, std::abs(light.cloud_transmittance - std::exp(-tau)));
    std::printf("point (%.0f, %.0f, %.0f): T_atm %.5f %.5f %.5f (ref %.5f %.5f %.5f), T_cloud %.4f (ref %.4f)\n", p.x,
                p.y, p.z, light.atmosphere_transmittance.x, light.atmosphere_transmittance.y,
                light.atmosphere_transmittance.z, T[0], T[1], T[2], light.cloud_transmittance, std::exp(-tau));
  }
  // The transmittance LUT's own accuracy (2.3e-5, transmittance_lut_test) plus the sun disc's
  // average against the centre's value (the disc is 0.27 deg: ~1e-4 at 40 deg); the cloud light
  // march's 1.0e-3 at 64 steps (cloud_shadow_test). Measured: see the printout; bounds 3x that.
  EXPECT_LT(worst_t, 1e-3);
  EXPECT_LT(worst_cloud, 3e-3);
  // No clouds: T_cloud is 1.
  s.clouds.enabled = false;
  r.setScene(s);
  r.renderFrame();
  EXPECT_EQ(r.sunLight({0, 0, 300}).cloud_transmittance, 1.0);
}

TEST_F(LightingTest, SkyAmbientShMatchesTheReferenceIrradianceAndCoefficients) {
  const model::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const std::vector<ReferenceQuery> queries = lightingQueries();
  const auto ref_radiance = referenceRadiance(atm, queries, "lighting-earth");
  const std::vector<LightingNode> nodes = lightingNodes();
  Renderer r(glContext());
  double worst_e = 0, worst_c = 0, worst_truncation = 0, worst_up = 0;
  for (size_t ci = 0; ci < kLightingCases.size(); ++ci) {
    const LightingCase& lc = kLightingCases[ci];
    Scene s = smallScene(lc.sun_zenith_deg);
    s.camera.altitude_m = lc.altitude_m;
    r.setScene(s);
    r.renderFrame();
    const SkyAmbient amb = r.skyAmbient({0, 0, lc.altitude_m});
    // The reference's irradiance on a horizontal surface and its SH projection (sun at azimuth 0:
    // world direction (sin t cos p, sin t sin p, cos t), the y-odd terms vanish by symmetry).
    glm::dvec3 e_up(0.0);
    std::array<glm::dvec3, 9> c{};
    for (size_t n = 0; n < nodes.size(); ++n) {
      const auto& L = ref_radiance[ci * nodes.size() + n];
      const glm::dvec3 l(L[0], L[1], L[2]);
      const double mu = nodes[n].mu, st = std::sqrt(std::max(1 - mu * mu, 0.0)), ph = nodes[n].phi_deg * kDeg;
      const glm::dvec3 w(st * std::cos(ph), st * std::sin(ph), mu);
      if (mu > 0) e_up += l * mu * nodes[n].weight;
      const double y[9] = {0.282095, 0.0, 0.488603 * w.z, 0.488603 * w.x, 0.0, 0.0,
                           0.315392 * (3 * w.z * w.z - 1), 1.092548 * w.x * w.z, 0.546274 * (w.x * w.x - w.y * w.y)};
      for (size_t k = 0; k < 9; ++k) c[k] += l * y[k] * nodes[n].weight;
    }
    const glm::dvec3 e_gpu = amb.irradiance({0, 0, 1});
    // The degree-2 truncation alone: the reference's own SH, convolved the same way.
    SkyAmbient ref_sh;
    ref_sh.sh = c;
    const glm::dvec3 e_ref_sh = ref_sh.irradiance({0, 0, 1});
    for (int ch = 0; ch < 3; ++ch) {
      worst_e = std::max(worst_e, std::abs(e_gpu[ch] / e_up[ch] - 1.0));
      worst_up = std::max(worst_up, std::abs(amb.irradiance_up[ch] / e_up[ch] - 1.0));
      worst_truncation = std::max(worst_truncation, std::abs(e_ref_sh[ch] / e_up[ch] - 1.0));
      for (size_t k = 0; k < 9; ++k) worst_c = std::max(worst_c, std::abs(amb.sh[k][ch] - c[k][ch]) / c[0][ch]);
    }
    std::printf("altitude %.0f m, sun %.0f deg: E_up %.5f %.5f %.5f, from the SH %.5f %.5f %.5f, reference integral "
                "%.5f %.5f %.5f\n",
                lc.altitude_m, lc.sun_zenith_deg, amb.irradiance_up.x, amb.irradiance_up.y, amb.irradiance_up.z, e_gpu.x,
                e_gpu.y, e_gpu.z, e_up.x, e_up.y, e_up.z);
    std::printf("  c0 %.5f (ref %.5f)  c2 %.5f (ref %.5f)  c3 %.5f (ref %.5f)  c6 %.5f (ref %.5f)  [550 nm]\n",
                amb.sh[0].y, c[0].y, amb.sh[2].y, c[2].y, amb.sh[3].y, c[3].y, amb.sh[6].y, c[6].y);
  }
  std::printf("worst: E_up %.2f%%; from the GPU SH %.2f%% (the degree-2 truncation alone %.2f%%); SH coefficients "
              "%.2f%% of c0\n",
              100 * worst_up, 100 * worst_e, 100 * worst_truncation, 100 * worst_c);
  // Measured (1024 directions x 32 march steps; the reference 288 nodes): E_up 0.53% (bound 1.5%,
  // about 3x); SH coefficients 10.0% of c0 (bound 12%: c0 and the sun-ward dipole c3 at a low
  // sun converge towards the reference with more directions, 7.3% at 9216, so part of it is the
  // sampling of the aureole and the horizon band). The SH's own irradiance(up) is off by the
  // degree-2 truncation (up to 36% at 8 km, the reference's own SH as much): printed, not a gate
  // of the engine; hosts shading horizontal surfaces use irradiance_up.
  EXPECT_LT(worst_up, 0.015);
  EXPECT_LT(worst_c, 0.12);
}

}  // namespace
}  // namespace sky::test
