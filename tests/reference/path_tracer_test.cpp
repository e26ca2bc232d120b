// Spherical-shell path tracer: closed forms, agreement with the single-scattering quadrature
// (single_scattering.h) at order 1, majorant bookkeeping, determinism.
#include "reference/path_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sky/model/atmosphere_file.h"
#include "reference/geometry.h"
#include "reference/single_scattering.h"

namespace sky::ref {
namespace {

const std::vector<double> kRgb{680, 550, 440};

ViewQuery query(double altitude, double sun_zenith_deg, double view_zenith_deg, double az_deg) {
  ViewQuery q;
  q.altitude_m = altitude;
  q.sun_zenith = sun_zenith_deg * std::numbers::pi / 180;
  q.view_zenith = view_zenith_deg * std::numbers::pi / 180;
  q.view_azimuth = az_deg * std::numbers::pi / 180;
  return q;
}

PathTraceOptions options(long samples, int max_orders = -1) {
  PathTraceOptions o;
  o.samples = samples;
  o.seed = 2024;
  o.max_orders = max_orders;
  o.threads = 2;
  return o;
}

Atmosphere emptyAtmosphere() {
  Atmosphere a = loadPreset("earth", kRgb);
  for (Component& c : a.components) {
    std::fill(c.sigma_a.begin(), c.sigma_a.end(), 0.0);
    std::fill(c.sigma_s.begin(), c.sigma_s.end(), 0.0);
  }
  return a;
}

TEST(PathTracer, EmptyAtmosphere) {
  const Atmosphere a = emptyAtmosphere();
  const RadianceEstimate sky = pathTraceRadiance(a, query(0, 40, 60, 30), options(2000));
  for (size_t l = 0; l < kRgb.size(); ++l) {
    EXPECT_EQ(sky.radiance[l], 0.0);
    EXPECT_EQ(sky.transmittance[l], 1.0);
  }
  // Looking at the ground from 1 km: the Lambertian ground lit by the uniform solar disc,
  // L = (albedo / pi) E_sun <cos> with <cos> = mu_s (1 + cos alpha) / 2 over the disc, mu_s
  // the sun's cosine to the local vertical at the ground point (which is ~1.7 km away, where
  // the vertical is tilted by 2.7e-4 rad: a 2e-4 effect).
  const ViewQuery q = query(1000, 40, 120, 30);
  const RadianceEstimate ground = pathTraceRadiance(a, q, options(20000));
  const double r0 = a.bottom_radius_m + q.altitude_m;
  const double t = distanceToGround(r0, std::cos(q.view_zenith), a.bottom_radius_m);
  const double sv = std::sin(q.view_zenith);
  const double gx = t * sv * std::cos(q.view_azimuth), gy = t * sv * std::sin(q.view_azimuth),
               gz = r0 + t * std::cos(q.view_zenith);
  const double mu_s = (gx * std::sin(q.sun_zenith) + gz * std::cos(q.sun_zenith)) /
                      std::sqrt(gx * gx + gy * gy + gz * gz);
  for (size_t l = 0; l < kRgb.size(); ++l) {
    const double exact = a.ground_albedo[l] / std::numbers::pi * a.solar_irradiance[l] * mu_s *
                         (1 + std::cos(a.sun_angular_radius_rad)) / 2;
    EXPECT_NEAR(ground.radiance[l], exact, 1e-9 * exact + 4 * ground.std_error[l]);
    EXPECT_EQ(ground.transmittance[l], 0.0);
  }
}

// Order 1 against the single-scattering quadrature, within 3 combined sigma (the quadrature is
// deterministic; its phase at the disc centre differs from the disc average by < 3e-4, covered
// by a 0.05% allowance).
void expectOrderOneAgrees(const char* what, const std::string& preset, const ViewQuery& q,
                          long samples) {
  const Atmosphere a = loadPreset(preset, kRgb);
  const RadianceEstimate e = pathTraceRadiance(a, q, options(samples, 1));
  const OrderOneResult s = singleScattering(a, q);
  for (size_t l = 0; l < kRgb.size(); ++l) {
    EXPECT_NEAR(e.radiance[l], s.radiance[l], 3 * e.std_error[l] + 5e-4 * s.radiance[l])
        << what << " wavelength " << kRgb[l];
    std::printf("%-34s %3.0f nm  PT %.6e +- %.1e  SS %.6e  (%+.2f sigma)\n", what, kRgb[l],
                e.radiance[l], e.std_error[l], s.radiance[l],
                (e.radiance[l] - s.radiance[l]) / e.std_error[l]);
  }
}

TEST(PathTracer, OrderOneMatchesSingleScatteringQuadrature) {
  expectOrderOneAgrees("earth ground, sun 45, view 60", "earth", query(0, 45, 60, 90), 40000);
  expectOrderOneAgrees("earth ground, towards the sun", "earth", query(0, 60, 55, 0), 40000);
  expectOrderOneAgrees("earth from 100 km, at the ground", "earth", query(100e3, 30, 150, 30), 20000);
  expectOrderOneAgrees("earth 1 km, sun 5 deg below horizon", "earth", query(1000, 95, 70, 10), 40000);
  expectOrderOneAgrees("clear-sky-2016 ground", "clear-sky-2016", query(0, 50, 70, 120), 40000);
}

TEST(PathTracer, MajorantsHoldOnPresetsAndWrongOnesFailLoudly) {
  for (const char* preset : {"earth", "clear-sky-2016"}) {
    const Atmosphere a = loadPreset(preset, kRgb);
    RadianceEstimate e;
    EXPECT_NO_THROW(e = pathTraceRadiance(a, query(0, 70, 80, 45), options(4000)));
    EXPECT_EQ(e.majorant_violations, 0) << preset;
    EXPECT_GT(e.tentative_collisions, 0) << preset;
  }
  const Atmosphere a = loadPreset("earth", kRgb);
  PathTraceOptions wrong = options(4000);
  wrong.majorant_scale = 0.5;
  EXPECT_THROW(pathTraceRadiance(a, query(0, 70, 80, 45), wrong), std::runtime_error);
}

TEST(PathTracer, DeterministicPerSeedAcrossThreadCounts) {
  const Atmosphere a = loadPreset("earth", kRgb);
  PathTraceOptions o = options(3000);
  o.threads = 1;
  const RadianceEstimate one = pathTraceRadiance(a, query(0, 45, 60, 90), o);
  o.threads = 2;
  const RadianceEstimate two = pathTraceRadiance(a, query(0, 45, 60, 90), o);
  EXPECT_EQ(one.radiance, two.radiance);
  EXPECT_EQ(one.std_error, two.std_error);
}

TEST(PathTracer, StopsAtTargetRelativeError) {
  const Atmosphere a = loadPreset("earth", kRgb);
  PathTraceOptions o = options(2000000);
  o.target_rel_error = 0.01;
  const RadianceEstimate e = pathTraceRadiance(a, query(0, 45, 60, 90), o);
  EXPECT_LT(e.paths, o.samples);
  for (size_t l = 0; l < kRgb.size(); ++l) EXPECT_LE(e.std_error[l], 0.01 * e.radiance[l]);
}

TEST(PathTracer, RejectsBadQueries) {
  const Atmosphere a = loadPreset("earth", kRgb);
  EXPECT_THROW(pathTraceRadiance(a, query(-1, 45, 60, 0), options(10)), std::invalid_argument);
  EXPECT_THROW(pathTraceRadiance(a, query(0, 45, 60, 0), options(0)), std::invalid_argument);
}

}  // namespace
}  // namespace sky::ref
