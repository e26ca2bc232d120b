// Free-flight sampling and residual ratio tracking against brute-force optical depths, for
// every profile kind, including the 3D grid walked by the majorant-grid DDA.
#include "reference/delta_tracking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace sky::ref {
namespace {

constexpr double kRb = 6360e3, kRt = 6420e3;

Vec3 mcDirection(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

// Optical depth of rho along [ta, tb] by the midpoint rule with n steps (reference).
double bruteForceDepth(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                       double sigma, int n = 400000) {
  const double dt = (tb - ta) / n;
  double tau = 0;
  for (int i = 0; i < n; ++i) tau += sigma * trackedDensity(c, ray, ta + (i + 0.5) * dt) * dt;
  return tau;
}

struct Estimate {
  double mean, se;
};

Estimate meanTransmittance(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                           double sigma, TrackingStats& st, int n = 200000) {
  Rng rng(3, 1);
  std::vector<MajorantPiece> scratch;
  double s = 0, s2 = 0;
  for (int i = 0; i < n; ++i) {
    const double T = estimateTransmittance(c, sigma, ray, ta, tb, rng, st, scratch);
    s += T;
    s2 += T * T;
  }
  const double m = s / n;
  return {m, std::sqrt(std::max(0.0, s2 / n - m * m) / n)};
}

// P(no collision before tb) from free-flight sampling must equal the transmittance.
Estimate escapeProbability(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                           double sigma, TrackingStats& st, int n = 200000) {
  Rng rng(5, 2);
  std::vector<MajorantPiece> scratch;
  long escaped = 0;
  for (int i = 0; i < n; ++i)
    if (!(sampleFreeFlight(c, sigma, ray, ta, tb, rng, st, scratch) < tb)) ++escaped;
  const double p = double(escaped) / n;
  return {p, std::sqrt(p * (1 - p) / n)};
}

void checkComponent(const char* what, const TrackedComponent& c, const TrackRay& ray, double ta,
                    double tb, double sigma) {
  const double exact = std::exp(-bruteForceDepth(c, ray, ta, tb, sigma));
  TrackingStats st;
  const Estimate t = meanTransmittance(c, ray, ta, tb, sigma, st);
  const Estimate e = escapeProbability(c, ray, ta, tb, sigma, st);
  EXPECT_EQ(st.violations, 0) << what;
  EXPECT_NEAR(t.mean, exact, 4 * t.se + 1e-12) << what << " ratio tracking";
  EXPECT_NEAR(e.mean, exact, 4 * e.se + 1e-12) << what << " free flight";
  std::printf("%-28s T = %.6f  ratio %.6f +- %.1e  free-flight %.6f +- %.1e\n", what, exact,
              t.mean, t.se, e.mean, e.se);
}

TEST(DeltaTracking, ExponentialProfileAlongRays) {
  DensityProfile mie;
  mie.kind = DensityProfile::Kind::Exponential;
  mie.scale_height_m = 1200;
  const TrackedComponent c = makeTrackedComponent(mie, kRb, kRt);
  // Horizontal from 500 m (through the tangent point, a long grazing path), slanted down to the
  // ground, and up at 30 degrees from the ground.
  const Vec3 o{0, 0, kRb + 500};
  const TrackRay horizontal(o, Vec3{1, 0, 0});
  const double t_top = std::sqrt(kRt * kRt - (kRb + 500) * (kRb + 500));
  checkComponent("exp, horizontal grazing", c, horizontal, 0, t_top, 4e-6);
  checkComponent("exp, horizontal, from -t", c, horizontal, -t_top, t_top, 1e-6);
  const TrackRay up(Vec3{0, 0, kRb}, Vec3{std::cos(0.5), 0, std::sin(0.5)});
  checkComponent("exp, upwards", c, up, 0, 100e3, 2e-5);
}

TEST(DeltaTracking, LayersAndConstantProfiles) {
  DensityProfile tent;
  tent.kind = DensityProfile::Kind::Layers;
  tent.layer_altitude_m = {10e3, 25e3, 40e3};
  tent.layer_density = {0, 1, 0};
  const TrackedComponent c = makeTrackedComponent(tent, kRb, kRt);
  const TrackRay slant(Vec3{0, 0, kRb}, Vec3{std::sin(1.2), 0, std::cos(1.2)});
  checkComponent("tent, slant", c, slant, 0, 150e3, 2e-5);
  const TrackRay grazing(Vec3{0, 0, kRb + 20e3}, Vec3{1, 0, 0});
  checkComponent("tent, grazing at 20 km", c, grazing, -400e3, 400e3, 1e-6);
  DensityProfile constant;
  const TrackedComponent k = makeTrackedComponent(constant, kRb, kRt);
  // Constant density: every ratio-tracking estimate is exact (no events are needed).
  TrackingStats st;
  Rng rng(1, 1);
  std::vector<MajorantPiece> scratch;
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(estimateTransmittance(k, 1e-3, slant, 0, 1000, rng, st, scratch), std::exp(-1.0),
                1e-15);
  EXPECT_EQ(st.tentative, 0);
  checkComponent("constant, slant", k, slant, 0, 1000, 1e-3);
}

TEST(DeltaTracking, GridMediumThroughMajorantGrid) {
  auto grid = std::make_shared<DensityGrid>();
  grid->nx = 20;
  grid->ny = 12;
  grid->nz = 17;
  grid->lo = {-5e3, -3e3, kRb};
  grid->hi = {5e3, 3e3, kRb + 4e3};
  Rng rng(11, 0);
  for (int i = 0; i < grid->nx * grid->ny * grid->nz; ++i)
    grid->values.push_back(rng.uniform() < 0.3 ? 0.0 : 4 * rng.uniform());
  DensityProfile p;
  p.kind = DensityProfile::Kind::Grid;
  p.grid = grid;
  const TrackedComponent c = makeTrackedComponent(p, kRb, kRt);
  const TrackRay diagonal(Vec3{-6e3, -2e3, kRb + 100}, mcDirection(1, 0.3, 0.35));
  checkComponent("grid, diagonal", c, diagonal, 0, 14e3, 2e-4);
  const TrackRay axis(Vec3{-6e3, 0, kRb + 2e3}, Vec3{1, 0, 0});
  checkComponent("grid, along x", c, axis, 0, 12e3, 2e-4);
}

TEST(DeltaTracking, TooSmallMajorantIsCounted) {
  DensityProfile rayleigh;
  rayleigh.kind = DensityProfile::Kind::Exponential;
  rayleigh.scale_height_m = 8000;
  const TrackedComponent wrong = makeTrackedComponent(rayleigh, kRb, kRt, 0.5);
  const TrackRay up(Vec3{0, 0, kRb}, Vec3{0, 0, 1});
  TrackingStats st;
  meanTransmittance(wrong, up, 0, 60e3, 1e-4, st, 1000);
  EXPECT_GT(st.violations, 0);
  const TrackedComponent right = makeTrackedComponent(rayleigh, kRb, kRt);
  TrackingStats ok;
  meanTransmittance(right, up, 0, 60e3, 1e-4, ok, 1000);
  EXPECT_EQ(ok.violations, 0);
  EXPECT_GT(ok.tentative, 0);
}

}  // namespace
}  // namespace sky::ref
