// The cloud density of docs/clouds.md section 5 and its majorant bound (cloud_field.h), and the
// ray/shell geometry and trackers built on it (cloud_tracking.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reference/cloud_field.h"
#include "reference/cloud_tracking.h"
#include "reference/rng.h"
#include "cloud_test_util.h"

namespace sky::ref {
namespace {

// Smaller volumes than section 4's: the density is defined at any size, and the bake is fast.
CloudFieldOptions smallVolumes() {
  CloudFieldOptions o;
  o.volume_sizes = {32, 16, 32, 64};
  return o;
}

TEST(CloudField, ValidationNamesTheField) {
  CloudParams p;
  p.coverage = 1.5;
  try {
    validateCloudParams(p);
    FAIL() << "accepted coverage 1.5";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clouds.coverage must be in [0, 1]"), std::string::npos) << e.what();
  }
  p = {};
  p.top_m = 1000;
  EXPECT_THROW(validateCloudParams(p), std::invalid_argument);  // bottom 1500 >= top
  p = {};
  p.detail_strength = 0.95;
  EXPECT_THROW(CloudField(p, smallVolumes()), std::invalid_argument);
  p = {};
  p.extinction_per_m = std::nan("");
  EXPECT_THROW(validateCloudParams(p), std::invalid_argument);
}

TEST(CloudField, AltitudeIsExactOnTheAxisAndCurvedOffIt) {
  CloudParams p;
  CloudFieldOptions o;
  o.homogeneous_density = 1;
  const CloudField f(p, o);
  EXPECT_EQ(f.altitude({0, 0, 1234.5}), 1234.5);
  // 10 km sideways on the ground plane: h = sqrt(R^2 + x^2) - R = x^2 / (sqrt(R^2 + x^2) + R).
  const double R = p.planet_radius_m, x = 1e4;
  EXPECT_NEAR(f.altitude({x, 0, 0}), x * x / (std::sqrt(R * R + x * x) + R), 1e-9);
}

TEST(CloudField, DensityRangeProfileAndCoverageMonotonicity) {
  CloudParams p;
  const CloudField f(p, smallVolumes());
  CloudParams p1 = p;
  p1.coverage = 1;
  const CloudField overcast(p1, smallVolumes());
  CloudParams p0 = p;
  p0.coverage = 0;
  const CloudField clear(p0, smallVolumes());
  Rng rng(5, 0);
  int positive = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3 x{rng.uniform() * 80000 - 40000, rng.uniform() * 80000 - 40000, 1000 + rng.uniform() * 3500};
    const double rho = f.density(x);
    ASSERT_GE(rho, 0.0);
    ASSERT_LE(rho, 1.0);
    positive += rho > 0;
    if (f.altitude(x) < p.bottom_m || f.altitude(x) > p.top_m) {
      EXPECT_EQ(rho, 0.0);
    }
    EXPECT_GE(overcast.density(x), rho);  // rho is non-decreasing in c, c in coverage
    EXPECT_EQ(clear.density(x), 0.0);     // coverage 0: c = saturate(wc - 1) = 0
  }
  EXPECT_GT(positive, 500);  // the default layer has clouds
  // H(0, t) = 0 (rounded base) and H(1, t) = 0 (top(t) <= 1): no density at the shell faces.
  for (int k = 0; k < 100; ++k) {
    const double x = rng.uniform() * 1e4, y = rng.uniform() * 1e4;
    EXPECT_EQ(overcast.density({x, y, p.bottom_m + (x * x + y * y) / (2 * p.planet_radius_m)}), 0.0);
  }
  EXPECT_EQ(overcast.density({0, 0, p.top_m}), 0.0);
}

// The bound the trackers rely on: 1e5 random points on random segments never exceed the
// segment's majorant (small volumes here; slow/cloud_reference_slow_test.cpp repeats it with
// section 4's sizes).
TEST(CloudField, MajorantBoundsDensityOnRandomSegments) {
  CloudParams p;
  p.coverage = 0.7;
  p.offset_m[0] = -3.3e6;  // far from the origin: the wrap of every lookup is exercised
  p.time_s = 1234;
  const CloudField f(p, smallVolumes());
  const MajorantCheck c = checkMajorantOnRandomSegments(f, 100000, 6);
  EXPECT_EQ(c.violations, 0);
  ASSERT_GT(c.nonzero, 1000);
  // Tight enough to be useful (mean sigma / sigma_maj where the majorant is positive).
  EXPECT_GT(c.mean_ratio, 0.05);
  std::printf("majorant: mean sigma / sigma_maj %.3f over %d positive segments\n", c.mean_ratio, c.nonzero);
}

TEST(CloudField, ZeroCoverageMajorantIsZero) {
  CloudParams p;
  p.coverage = 0;
  const CloudField f(p, smallVolumes());
  Rng rng(7, 0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 a{rng.uniform() * 1e5, rng.uniform() * 1e5, 2000};
    EXPECT_EQ(f.majorant(a, {a.x + 200, a.y - 100, 2500}), 0.0);
  }
}

TEST(CloudTracking, ShellIntervalsOfVerticalAndGrazingRays) {
  CloudParams p;
  CloudFieldOptions o;
  o.homogeneous_density = 1;
  const CloudField f(p, o);
  // Straight up from the ground: the shell is [bottom, top].
  ShellIntervals s = shellIntervals(f, {0, 0, 0}, {0, 0, 1});
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(s.t0[0], 1500, 1e-6);
  EXPECT_NEAR(s.t1[0], 4000, 1e-6);
  // From inside the layer, downwards: to the bottom, then the ground ends the ray.
  s = shellIntervals(f, {0, 0, 2000}, {0, 0, -1});
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(s.t1[0], 500, 1e-6);
  EXPECT_TRUE(hitsGround(f, {0, 0, 2000}, {0, 0, -1}));
  EXPECT_FALSE(hitsGround(f, {0, 0, 2000}, {0, 0, 1}));
  // Horizontal from inside the layer at 1600 m: it dips below the bottom? No: a horizontal ray
  // only rises. It leaves the top where (R + 1600)^2 + t^2 = (R + 4000)^2.
  const double R = p.planet_radius_m;
  s = shellIntervals(f, {0, 0, 1600}, {1, 0, 0});
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(s.t1[0], std::sqrt((R + 4000) * (R + 4000) - (R + 1600) * (R + 1600)), 1e-3);
  // Slightly downwards from 1600 m: below the bottom sphere and back into the shell.
  const double dz = -0.01;
  s = shellIntervals(f, {0, 0, 1600}, {std::sqrt(1 - dz * dz), 0, dz});
  EXPECT_EQ(s.count, 2);
}

TEST(CloudTracking, HomogeneousTransmittanceAndFreeFlights) {
  // Constant sigma_t = 0.002 / m in a 2500 m layer: tau = 5 straight up.
  CloudParams p;
  p.extinction_per_m = 0.002;
  CloudFieldOptions o;
  o.homogeneous_density = 1;
  const CloudField f(p, o);
  TrackingOptions topt;
  TrackingStats stats;
  const Vec3 origin{0, 0, 0}, up{0, 0, 1};
  const OpticalDepthTable table = opticalDepthTable(f, origin, up, 5.0, 40, topt, stats);
  EXPECT_NEAR(table.total(), 5.0, 1e-9);
  EXPECT_NEAR(table.distanceAt(2.5), 1500 + 1250, 1e-6);
  EXPECT_NEAR(opticalDepthToInfinity(f, {0, 0, 2000}, up, 7.0, 40, topt, stats), 4.0, 1e-9);
  // Ratio tracking is unbiased: mean of exp(-5) = 6.74e-3 within 4 SE; delta tracking escapes
  // with the same probability.
  Rng rng(8, 0);
  const int n = 40000;
  double s1 = 0, s2 = 0;
  int escaped = 0;
  for (int k = 0; k < n; ++k) {
    const double t = ratioTrackTransmittance(f, origin, up, rng, topt, stats);
    s1 += t;
    s2 += t * t;
    escaped += !deltaTrack(f, origin, up, rng, topt, stats).collided;
  }
  const double mean = s1 / n, se = std::sqrt((s2 / n - mean * mean) / (n - 1));
  EXPECT_NEAR(mean, std::exp(-5.0), 4 * se);
  const double pe = std::exp(-5.0), se_e = std::sqrt(pe * (1 - pe) / n);
  EXPECT_NEAR(static_cast<double>(escaped) / n, pe, 4 * se_e);
  EXPECT_EQ(stats.violations, 0);
  EXPECT_GT(stats.tentative_collisions, n);
}

TEST(CloudTracking, UnderestimatedMajorantIsCounted) {
  CloudParams p;
  CloudFieldOptions o;
  o.homogeneous_density = 1;
  o.majorant_scale = 0.5;
  const CloudField f(p, o);
  TrackingStats stats;
  Rng rng(9, 0);
  ratioTrackTransmittance(f, {0, 0, 0}, {0, 0, 1}, rng, {}, stats);
  EXPECT_GT(stats.violations, 0);
  EXPECT_NEAR(stats.worst_violation_ratio, 2.0, 1e-9);
}

}  // namespace
}  // namespace sky::ref
