// Optical depth: adaptive quadrature against closed forms written here independently.
#include <gtest/gtest.h>

#include <cmath>

#include "sky/model/atmosphere_file.h"
#include "reference/geometry.h"
#include "reference/medium.h"
#include "reference/sun_disc.h"
#include "reference/single_scattering.h"
#include "reference/transmittance.h"

namespace sky::ref {
namespace {

// Zenith optical depth of the earth preset from the ground to the top:
//   tau = sigma_R H_R (1 - e^{-60/8}) + sigma_M^t H_M (1 - e^{-60/1.2}) + sigma_O * 15 km
// (the ozone tent 10-25-40 km with peak 1 has the area 15 km).
double earthZenithTau(const Atmosphere& a, size_t l) {
  const double dz = a.top_radius_m - a.bottom_radius_m;
  double tau = 0;
  for (const Component& c : a.components) {
    const double ext = c.sigma_a[l] + c.sigma_s[l];
    if (c.name == "rayleigh") tau += ext * 8000 * (1 - std::exp(-dz / 8000));
    if (c.name == "mie") tau += ext * 1200 * (1 - std::exp(-dz / 1200));
    if (c.name == "ozone") tau += ext * 15000;
  }
  return tau;
}

TEST(Transmittance, EarthZenithMatchesTheAnalyticIntegral) {
  const Atmosphere a = loadPreset("earth", {680, 550, 440});
  for (bool closed : {true, false}) {
    ColumnOptions opt;
    opt.closed_forms = closed;  // false: adaptive Gauss-Kronrod on the vertical ray too
    const auto col = columnDensityAlongRay(a, a.bottom_radius_m, 1.0, 60e3, opt);
    const Spectrum tau = opticalDepthFromColumns(a, col);
    for (size_t l = 0; l < 3; ++l) {
      const double want = earthZenithTau(a, l);
      EXPECT_NEAR(tau[l], want, 1e-6 * want) << (closed ? "closed form" : "quadrature");
      EXPECT_NEAR(std::exp(-tau[l]), std::exp(-want), 1e-6 * std::exp(-want));
    }
  }
  // And through the public transmittance: same to 1e-6 relative.
  const Spectrum T = transmittanceToTop(a, a.bottom_radius_m, 1.0);
  for (size_t l = 0; l < 3; ++l) EXPECT_NEAR(T[l], std::exp(-earthZenithTau(a, l)), 1e-6 * T[l]);
}

TEST(Transmittance, QuadratureAgreesWithClosedFormsOnPartialVerticalRays) {
  const Atmosphere a = loadPreset("earth", {550});
  ColumnOptions quad;
  quad.closed_forms = false;
  // From 3 km down to 0, and from 12 km up to 33 km (crossing the tent's vertex at 25 km).
  for (auto [h0, mu, d] : {std::tuple{3e3, -1.0, 3e3}, std::tuple{12e3, 1.0, 21e3}}) {
    const auto q = columnDensityAlongRay(a, a.bottom_radius_m + h0, mu, d, quad);
    const auto c = columnDensityAlongRay(a, a.bottom_radius_m + h0, mu, d);
    const double h1 = h0 + mu * d;
    EXPECT_NEAR(c[0], 8000 * std::abs(std::exp(-h0 / 8000) - std::exp(-h1 / 8000)), 1e-12 * c[0]);
    for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(q[k], c[k], 1e-9 * std::max(c[k], 1e-3));
  }
  // The tent between 12 and 33 km: integral of the piecewise-linear profile.
  const double tent = (25 - 12) * (2.0 / 15 + 1.0) / 2 + (33 - 25) * (1.0 + 7.0 / 15) / 2;
  EXPECT_NEAR(layersColumnVertical(a.components[2].density, 12e3, 33e3), tent * 1e3, 1e-6);
}

TEST(Transmittance, HomogeneousMedium) {
  const Atmosphere a = atmosphereFromJson(nlohmann::json::parse(R"({
      "bottom_radius_m": 1e6, "top_radius_m": 1.1e6, "solar_irradiance": 1,
      "components": [ { "sigma_s": 2e-5, "sigma_a": 1e-5, "density": { "type": "constant" } } ] })"),
                                          {500});
  // exp(-sigma_t d) along any chord inside the shell, by the closed form and by quadrature.
  const double r = 1.05e6, mu = 0.3, d = 2e4;
  EXPECT_NEAR(homogeneousTransmittance({3e-5}, d)[0], std::exp(-0.6), 1e-15);
  ColumnOptions quad;
  quad.closed_forms = false;
  EXPECT_NEAR(columnDensityAlongRay(a, r, mu, d, quad)[0], d, 1e-9 * d);
  const Vec3 p{0, 0, r}, q{d * std::sqrt(1 - mu * mu), 0, r + d * mu};
  EXPECT_NEAR(transmittanceBetween(a, p, q)[0], std::exp(-3e-5 * d), 1e-12);
  // A chord leaving the shell through the top only counts its inside part.
  const double inside = distanceToTop(r, 1.0, 1.1e6);
  EXPECT_NEAR(transmittanceBetween(a, {0, 0, r}, {0, 0, 1.3e6})[0], std::exp(-3e-5 * inside), 1e-12);
}

TEST(Transmittance, SlantRaysMatchAFineMidpointSum) {
  // A grazing ray from 2 km through the tangent point to the top against a 2e5-step midpoint
  // sum of the densities (independent of the adaptive machinery; midpoint error ~1e-8 here).
  const Atmosphere a = loadPreset("earth", {550});
  const double r = a.bottom_radius_m + 2e3, mu = horizonMu(r, a.bottom_radius_m) + 1e-4;
  const double d = distanceToTop(r, mu, a.top_radius_m);
  const auto col = columnDensityAlongRay(a, r, mu, d);
  const int n = 200000;
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * d / n;
    double rho[3];
    componentDensitiesAtRadius(a, radiusAt(r, mu, t), rho);
    for (int c = 0; c < 3; ++c) sum[c] += rho[c] * d / n;
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(col[static_cast<size_t>(c)], sum[c], 2e-6 * sum[c]) << c;
}

TEST(SunDisc, PartialSunsetIsTheVisibleAreaFraction) {
  // f = 1 above the horizon: <f> is the visible fraction of the disc. Centre on the horizon:
  // one half; centre alpha/2 below: the circular segment area (acos(1/2) - sqrt(3)/4) / pi.
  const double alpha = 0.004675;
  auto one = [](double, double* v) { v[0] = 1; };
  double out[1];
  averageOverSunDisc(0.0, alpha, 0.0, 1, one, out);
  EXPECT_NEAR(out[0], 0.5, 1e-12);
  averageOverSunDisc(std::sin(-alpha / 2), alpha, 0.0, 1, one, out);
  EXPECT_NEAR(out[0], (std::acos(0.5) - 0.5 * std::sqrt(0.75)) / M_PI, 1e-6);
  averageOverSunDisc(std::sin(-2 * alpha), alpha, 0.0, 1, one, out);
  EXPECT_EQ(out[0], 0.0);
  averageOverSunDisc(std::sin(0.1), alpha, 0.0, 1, one, out);
  EXPECT_NEAR(out[0], 1.0, 1e-12);
}

TEST(SunDisc, DirectIrradianceAtTheTopIsTheSolarConstantTimesCos) {
  const Atmosphere a = loadPreset("earth", {550});
  const Spectrum e = directIrradiance(a, a.top_radius_m + 1e5, std::cos(0.5));
  EXPECT_NEAR(e[0], a.solar_irradiance[0] * std::cos(0.5), 1e-9);
  const Spectrum g = directIrradiance(a, a.bottom_radius_m, 1.0);
  EXPECT_NEAR(g[0], a.solar_irradiance[0] * transmittanceToTop(a, a.bottom_radius_m, 1.0)[0], 1e-9);
}

}  // namespace
}  // namespace sky::ref
