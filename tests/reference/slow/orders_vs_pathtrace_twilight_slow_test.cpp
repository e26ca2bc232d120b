// The scattering-orders solver (all orders, default grid) against the path tracer in twilight:
// the sun 5-18 deg below the horizon, from the ground, 1 km, 10 km and 100 km, and the limb from orbit
// with the terminator across it. The path tracer runs kSeeds independent seeds; their spread
// checks its standard error, which in twilight used to be underestimated (heavy-tailed
// estimates: rare paths through the lit atmosphere far away), before the comparison uses it.
//
// Per case and wavelength, with L_k, s_k the seeds' estimates and standard errors:
//   mean L = sum L_k / K, its sigma = sqrt(sum s_k^2) / K;
//   the seeds' sample standard deviation over the rms s_k within [kSpreadLow, kSpreadHigh]
//   (for K = 4 and honest errors, sd / sigma is chi(3) / sqrt(3): below 0.10 or above 2.5 with
//   probability ~1e-3 and ~3e-4);
//   |orders - mean L| <= 3 sigma, and sigma <= 1% of L (the comparison has teeth).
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
constexpr int kSeeds = 4;
constexpr double kSpreadLow = 0.10, kSpreadHigh = 2.5;
// Measured 2026-12-18: at most 0.83% (sun 93, 680 nm) over sun 85-105; bound x 1.25.
constexpr double kGroundTolerance = 0.0104;

struct TwilightCase {
  double altitude, sun_zenith, view_zenith, view_azimuth;
  long samples;  // per seed
  // The comparison's teeth: the path tracer's sigma at most this fraction of L. 1% wherever the
  // paths reach it in minutes; see the case list for the one that cannot.
  double max_relative_sigma = 1e-2;
};

using OrdersVsPathTraceTwilightSlow = EarthOrdersSuite<TwilightCase>;

TEST_P(OrdersVsPathTraceTwilightSlow, AgreesWithin3SigmaOfSeedCheckedErrors) {
  const TwilightCase c = GetParam();
  const ViewQuery q{c.altitude, c.sun_zenith * kDeg, c.view_zenith * kDeg, c.view_azimuth * kDeg};
  const SkyRadiance orders = solver_->radiance(q);
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, var[3] = {0, 0, 0};
  for (int k = 0; k < kSeeds; ++k) {
    PathTraceOptions po;
    po.samples = c.samples;
    po.seed = 4000ull + static_cast<unsigned long long>(k);
    const RadianceEstimate pt = pathTraceRadiance(*atm_, q, po);
    for (size_t w = 0; w < 3; ++w) {
      sum[w] += pt.radiance[w];
      sum2[w] += pt.radiance[w] * pt.radiance[w];
      var[w] += pt.std_error[w] * pt.std_error[w];
    }
  }
  for (size_t w = 0; w < 3; ++w) {
    const double L = sum[w] / kSeeds, sigma = std::sqrt(var[w]) / kSeeds;
    const double sd = std::sqrt(std::max(sum2[w] - kSeeds * L * L, 0.0) / (kSeeds - 1));
    const double spread = sd / std::sqrt(var[w] / kSeeds), d = orders.radiance[w] - L;
    std::printf("case h=%g sz=%g vz=%g az=%g %g nm: orders %.7g pathtrace %.7g +- %.7g (%.2f%%), seeds' sd / sigma "
                "%.2f, diff %+.3f%% (%+.2f sigma)\n",
                c.altitude, c.sun_zenith, c.view_zenith, c.view_azimuth, atm_->wavelengths_nm[w], orders.radiance[w], L,
                sigma, 100 * sigma / L, spread, 100 * d / L, d / sigma);
    EXPECT_LE(sigma, c.max_relative_sigma * L) << "too few samples for a meaningful comparison";
    EXPECT_GE(spread, kSpreadLow) << atm_->wavelengths_nm[w] << " nm: the seeds agree too well for their errors";
    EXPECT_LE(spread, kSpreadHigh) << atm_->wavelengths_nm[w] << " nm: the standard error is underestimated";
    EXPECT_LE(std::abs(d), 3 * sigma) << atm_->wavelengths_nm[w] << " nm";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Earth, OrdersVsPathTraceTwilightSlow,
    // Samples per seed: sized from the sigmas measured on 2026-12-18 (docs/reference.md) for
    // sigma <= 1% at every wavelength. At 440 nm the estimates are heavy-tailed and sigma falls
    // slower than 1 / sqrt(samples) (1 km: 1.91% at 2e5, 1.34% at 8e5), so 102 deg and 1 km got
    // a margin over the 1 / sqrt estimate.
    // Sun 108 deg from the ground (astronomical twilight) is the exception: 2e5 paths per seed
    // gave sigma 42 / 9.2 / 14% at 680 / 550 / 440 nm, and 1% would take ~1700x the paths (about
    // 8 CPU hours here): the path tracer finds the high lit atmosphere by chance. That case
    // checks agreement at the path tracer's precision (sigma <= 50%), weaker evidence, and says so.
    ::testing::Values(TwilightCase{0, 96, 60, 0, 200000},           // ground, sun 6 deg below, towards it
                      TwilightCase{0, 96, 120, 0, 400000},          // the ground itself seen from 0 m
                      TwilightCase{0, 102, 60, 0, 3500000},         // 12 deg below
                      TwilightCase{0, 108, 60, 0, 200000, 0.5},     // 18 deg below (astronomical)
                      TwilightCase{1000, 99, 80, 30, 1800000},      // 1 km
                      TwilightCase{10000, 105, 80, 0, 350000},      // 10 km, deep twilight
                      TwilightCase{100e3, 95, 105, 0, 1000000},     // 100 km, below its horizon
                      TwilightCase{36000e3, 90, 171.32, 90, 100000}));  // the limb from orbit, terminator

// The ground seen from 0 m is (albedo / pi) E, E the ground irradiance the solver stores per mu_s
// node; in twilight E falls by ~e per degree and between two nodes must be interpolated as the
// sky is (geometrically where they differ by > 10%). Interpolated linearly, the ground at sun
// zenith 96 deg came out 9.3% brighter than the hemisphere integral of the solver's own sky
// (irradiance(): 16 x 24 Gauss-Legendre directions, which a 48 x 36 rule confirmed to 1e-4 at
// sun 96). Bound: the measured agreement (printed) with headroom, docs/reference.md.
using OrdersGroundTwilightSlow = EarthOrdersSuite<double>;

TEST_P(OrdersGroundTwilightSlow, GroundRadianceIsAlbedoOverPiTimesTheSkyIrradiance) {
  const double sun = GetParam();
  const SkyIrradiance e = solver_->irradiance(0, sun * kDeg);
  const SkyRadiance g = solver_->radiance({0, sun * kDeg, 120 * kDeg, 0});
  for (size_t w = 0; w < 3; ++w) {
    const double want = atm_->ground_albedo[w] / std::numbers::pi * (e.diffuse[w] + e.direct[w]);
    const double rel = g.radiance[w] / want - 1;
    std::printf("sun %5.1f %3.0f nm: ground %.7g, albedo / pi x E %.7g, %+.3f%%\n", sun, atm_->wavelengths_nm[w],
                g.radiance[w], want, 100 * rel);
    EXPECT_LT(std::abs(rel), kGroundTolerance) << atm_->wavelengths_nm[w] << " nm";
  }
}

INSTANTIATE_TEST_SUITE_P(Earth, OrdersGroundTwilightSlow, ::testing::Values(85.0, 90.0, 93.0, 96.0, 99.0, 102.0, 105.0));

}  // namespace
}  // namespace sky::ref
