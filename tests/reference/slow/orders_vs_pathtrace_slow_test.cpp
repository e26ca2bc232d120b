// The scattering-orders solver (all orders, default grid) against the unbiased path tracer at a
// spread of altitudes, sun and view angles: the ground, 1 km, 10 km, 100 km (40 km above the
// top), a view into the ground, the sun 5 deg below the horizon from the ground and from space.
// Agreement: |orders - pathtrace| <= 3 sigma_pt and <= 0.5% of the path tracer, with sample
// counts that make sigma <= 0.25% (each case checks it, so the comparison has teeth).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "sky/model/atmosphere_file.h"
#include "reference/path_tracer.h"
#include "reference/scattering_orders.h"
#include "earth_orders_suite.h"

namespace sky::ref {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Case {
  double altitude, sun_zenith, view_zenith, view_azimuth;
  long samples;
};

using OrdersVsPathTraceSlow = EarthOrdersSuite<Case>;

TEST_P(OrdersVsPathTraceSlow, AgreesWithin3SigmaAndHalfAPercent) {
  const Case c = GetParam();
  const ViewQuery q{c.altitude, c.sun_zenith * kDeg, c.view_zenith * kDeg, c.view_azimuth * kDeg};
  const SkyRadiance orders = solver_->radiance(q);
  PathTraceOptions po;
  po.samples = c.samples;
  po.seed = 2024;
  const RadianceEstimate pt = pathTraceRadiance(*atm_, q, po);
  for (size_t w = 0; w < 3; ++w) {
    const double L = pt.radiance[w], s = pt.std_error[w], d = orders.radiance[w] - L;
    std::printf("case h=%g sz=%g vz=%g az=%g %g nm: orders %.7g pathtrace %.7g +- %.7g  diff %+.3f%% (%+.2f sigma)\n",
                c.altitude, c.sun_zenith, c.view_zenith, c.view_azimuth, atm_->wavelengths_nm[w],
                orders.radiance[w], L, s, 100 * d / L, d / s);
    // The comparison must have teeth: sigma <= 0.25% (3 sigma <= 0.75%).
    EXPECT_LE(s, 2.5e-3 * L) << "too few samples for a meaningful comparison";
    EXPECT_LE(std::abs(d), 3 * s) << atm_->wavelengths_nm[w] << " nm";
    EXPECT_LE(std::abs(d), 5e-3 * L) << atm_->wavelengths_nm[w] << " nm";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Earth, OrdersVsPathTraceSlow,
    ::testing::Values(Case{0, 30, 60, 90, 400000},        // ground, day
                      Case{0, 60, 96, 120, 300000},       // view hits the ground at the camera
                      Case{1000, 60, 80, 150, 400000},    // 1 km
                      Case{10000, 75, 90, 45, 300000},    // 10 km, horizontal view
                      Case{100000, 60, 100, 30, 400000},  // camera 40 km above the top, limb
                      Case{100000, 95, 105, 0, 1000000},  // sun 5 deg below the horizon, from space
                      Case{0, 95, 70, 0, 8000000}));      // sun 5 deg below the horizon, ground

}  // namespace
}  // namespace sky::ref
