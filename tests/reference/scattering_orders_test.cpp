// Scattering-orders solver sanity on coarse grids (fast): the phase integral's quadrature, order
// 2 positive, orders converge, determinism, and energy conservation in a conservative atmosphere.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <numbers>

#include "sky/model/atmosphere_file.h"
#include "reference/gauss_legendre.h"
#include "reference/scattering_orders.h"
#include "reference/single_scattering.h"

namespace sky::ref {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

OrdersOptions coarse(int orders) {
  OrdersOptions o;
  o.max_orders = orders;
  o.grid = {12, 12, 10, 9};
  o.table_r = 64;
  o.table_x = 128;
  o.table_sun_u = 256;
  o.threads = 2;
  return o;
}

TEST(ScatteringOrders, PhaseIntegralIsNormalisedAtEveryNode) {
  // sum_k' W_0[k][k'] = integral of p over the sphere = 1, for Rayleigh and Cornette-Shanks
  // g = 0.8, at every level and direction node, including the horizon and the poles.
  const Atmosphere a = loadPreset("earth", {550});
  const ScatteringOrdersSolver s(a, coarse(2));
  for (size_t p = 0; p < 2; ++p)
    for (size_t i = 0; i < 12; ++i)
      for (size_t k = 0; k < 20; ++k) EXPECT_NEAR(s.phaseNormalisation(p, i, k), 1.0, 1e-6) << p << " " << i << " " << k;
}

TEST(ScatteringOrders, RefusesAPhaseLobeNarrowerThanItsDirectionGrid) {
  // |g| = 0.9999 (model::limits::kAsymmetry's ends): a lobe ~1e-4 rad wide, which the direction
  // quadrature hits or misses instead of integrating (its integral over the sphere came out 166
  // at the default grid, and the orders grew 4x per order to 1e38). Refused before any order,
  // naming the component, its g and the method that can.
  for (double g : {0.9999, -0.9999}) {
    Atmosphere a = loadPreset("earth", {550});
    ASSERT_EQ(a.components[1].name, "mie");
    a.components[1].phase.g = g;
    try {
      const ScatteringOrdersSolver s(a, coarse(2));
      ADD_FAILURE() << "g " << g << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("'mie'"), std::string::npos) << m;
      EXPECT_NE(m.find(g > 0 ? "g 0.9999" : "g -0.9999"), std::string::npos) << m;
      EXPECT_NE(m.find("--method pathtrace"), std::string::npos) << m;
    }
  }
}

TEST(ScatteringOrders, HigherOrdersAddPositiveRadianceAndConverge) {
  const Atmosphere a = loadPreset("earth", {680, 550, 440});
  const ViewQuery queries[] = {{0, 30 * kDeg, 60 * kDeg, 90 * kDeg}, {0, 95 * kDeg, 70 * kDeg, 0},
                               {5e3, 80 * kDeg, 100 * kDeg, 180 * kDeg}, {1e5, 60 * kDeg, 110 * kDeg, 30 * kDeg}};
  const ScatteringOrdersSolver s1(a, coarse(1)), s2(a, coarse(2)), s3(a, coarse(3)), sall(a, coarse(-1));
  for (const ViewQuery& q : queries) {
    const auto l1 = s1.radiance(q), l2 = s2.radiance(q), l3 = s3.radiance(q), la = sall.radiance(q);
    for (size_t w = 0; w < 3; ++w) {
      EXPECT_GE(l1.radiance[w], 0.0);
      EXPECT_GT(l2.radiance[w], l1.radiance[w]);  // order 2 > 0
      EXPECT_GT(l3.radiance[w], l2.radiance[w]);
      EXPECT_GE(la.radiance[w], l3.radiance[w]);
      EXPECT_EQ(l1.radiance[w], l2.single_scattering[w]);  // order 1 is exact, never gridded
      // Each order is smaller than the previous one here (albedo <= 1, thin atmosphere).
      EXPECT_LT(l3.radiance[w] - l2.radiance[w], l2.radiance[w] - l1.radiance[w]);
    }
  }
  const auto& f = sall.report().order_fraction;
  ASSERT_GE(f.size(), 3u);
  for (size_t n = 1; n < f.size(); ++n) EXPECT_LT(f[n], f[n - 1]);
  EXPECT_LT(f.back(), 1e-3);
  EXPECT_EQ(sall.report().orders, static_cast<int>(f.size()) + 2);
  EXPECT_LT(sall.report().residual_estimate, 1e-3);
}

TEST(ScatteringOrders, DeterministicAcrossThreadCounts) {
  const Atmosphere a = loadPreset("earth", {550});
  OrdersOptions one = coarse(4), two = coarse(4);
  one.threads = 1;
  const ViewQuery q{1e3, 70 * kDeg, 80 * kDeg, 45 * kDeg};
  const double l1 = ScatteringOrdersSolver(a, one).radiance(q).radiance[0];
  const double l2 = ScatteringOrdersSolver(a, two).radiance(q).radiance[0];
  EXPECT_EQ(l1, l2);
}

TEST(ScatteringOrders, ConservativeAtmosphereOverBlackGroundConservesEnergy) {
  // Rayleigh only (no absorption), ground albedo 0: the flux leaving the top plus the flux
  // reaching the ground (direct + diffuse) equals the incident E_sun mu_s; truncating orders
  // can only lose some of it. Plane-parallel balance; the sphere's curvature moves < 1e-3 of
  // the flux sideways at a 30 deg sun.
  const Atmosphere a = atmosphereFromJson(nlohmann::json::parse(R"({
      "bottom_radius_m": 6360e3, "top_radius_m": 6420e3, "solar_irradiance": 1, "ground_albedo": 0,
      "components": [ { "name": "rayleigh", "sigma_s": 3.31e-5,
                        "density": { "type": "exponential", "scale_height_m": 8000 },
                        "phase": { "type": "rayleigh" } } ] })"),
                                          {440});
  const double sz = 30 * kDeg, incident = std::cos(sz);
  auto balance = [&](int orders) {
    const ScatteringOrdersSolver s(a, coarse(orders));
    const SkyIrradiance g = s.irradiance(0, sz);
    // Upward flux at the top: integral over the downward hemisphere of L |mu|.
    const GaussLegendreRule gm = gaussLegendre(16), gp = gaussLegendre(24);
    double up = 0;
    for (size_t i = 0; i < gm.x.size(); ++i)
      for (size_t j = 0; j < gp.x.size(); ++j) {
        const double mu = 0.5 * (1 + gm.x[i]);  // |mu| of the downward view
        const ViewQuery q{60e3, sz, std::numbers::pi - std::acos(mu), 0.5 * std::numbers::pi * (1 + gp.x[j])};
        up += 2 * 0.5 * gm.w[i] * mu * 0.5 * std::numbers::pi * gp.w[j] * s.radiance(q).radiance[0];
      }
    return (up + g.direct[0] + g.diffuse[0]) / incident;
  };
  const double b2 = balance(2), ball = balance(-1);
  EXPECT_LT(b2, ball);
  EXPECT_LE(ball, 1.0 + 2e-3);
  EXPECT_GE(ball, 1.0 - 5e-3);
}

}  // namespace
}  // namespace sky::ref
