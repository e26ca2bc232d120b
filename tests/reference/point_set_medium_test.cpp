// The point-set medium (point_set_medium.h): the kernel's normalisation, the BVH lookup against
// brute force, conservative box bounds and ray majorants, and the fit of a smooth density.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "reference/strategy_majorants.h"
#include "strategy_test_util.h"

namespace sky::ref::strategy {
namespace {

TEST(PointSetMedium, WendlandKernelIntegratesToOne) {
  // integral_0^1 4 pi q^2 W(q) dq by the midpoint rule (W is a polynomial: the error is ~1e-12).
  double s = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double q = (i + 0.5) / n;
    s += 4 * std::numbers::pi * q * q * wendlandC2(q) / n;
  }
  EXPECT_NEAR(s, 1.0, 1e-9);
  EXPECT_EQ(wendlandC2(1.0), 0.0);
  EXPECT_EQ(wendlandC2(1.5), 0.0);
}

TEST(PointSetMedium, BvhLookupEqualsBruteForce) {
  const auto particles = test::randomParticles(300, 4);
  PointSetSpec spec;
  spec.particles = particles;
  const auto m = makePointSetMedium(spec);
  Rng rng(8, 0);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vec3 x{rng.uniform(), rng.uniform(), rng.uniform()};
    const double a = m->sigmaT(x), b = pointSetDensityBruteForce(particles, x);
    worst = std::max(worst, std::abs(a - b) / std::max(b, 1e-300));
    ASSERT_NEAR(a, b, 1e-12 * b + 1e-300) << k;
  }
  std::printf("BVH vs brute force: worst relative difference %.2e\n", worst);
}

TEST(PointSetMedium, BoxBoundsAndRayMajorantsAreConservative) {
  const auto m = test::randomPointSetMedium();
  Rng rng(5, 0);
  long bad_box = 0, bad_ray = 0, checked = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 c{rng.uniform(), rng.uniform(), rng.uniform()};
    const double s = 0.02 + 0.3 * rng.uniform();
    const Box b{{c.x - s, c.y - s, c.z - s}, {c.x + s, c.y + s, c.z + s}};
    double lo = 0, hi = 0;
    m->sigmaTBounds(b, lo, hi);
    for (int q = 0; q < 20; ++q) {
      const double v = m->sigmaT({b.lo.x + 2 * s * rng.uniform(), b.lo.y + 2 * s * rng.uniform(), b.lo.z + 2 * s * rng.uniform()});
      if (v > hi || v < lo) ++bad_box;
    }
  }
  const auto native = m->nativeMajorant();
  std::vector<Segment> segs;
  for (int k = 0; k < 300; ++k) {
    const Ray r{{rng.uniform(), rng.uniform(), rng.uniform()}, test::unit(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5)};
    native->segments(r, -2, 2, 0, segs);
    for (const Segment& s : segs)
      for (int q = 0; q < 5; ++q) {
        const double t = s.t0 + rng.uniform() * (s.t1 - s.t0);
        ++checked;
        if (m->sigmaT(r.at(t)) > s.hi(t)) ++bad_ray;
      }
  }
  std::printf("box bound violations %ld, ray majorant violations %ld of %ld points\n", bad_box, bad_ray, checked);
  EXPECT_EQ(bad_box, 0);
  EXPECT_EQ(bad_ray, 0);
  EXPECT_GT(checked, 1000);
}

TEST(PointSetMedium, FitReproducesASmoothDensity) {
  // A Gaussian blob (sigma 0.2 m) on lattices of 0.1, 0.05 and 0.025 m (support 2 spacings): RMS
  // error relative to the mean density in the central 0.6 m cube, measured 7.11%, 2.15%, 1.18%
  // (the kernel's smoothing, then the lattice ripple's ~0.95% floor); asserted below 9%, 2.7%,
  // 1.5% and falling at least 1.6x per halving (measured 3.3x, 1.8x).
  auto f = [](const Vec3& p) {
    const double r2 = (p.x - 0.5) * (p.x - 0.5) + (p.y - 0.5) * (p.y - 0.5) + (p.z - 0.5) * (p.z - 0.5);
    return std::exp(-r2 / (2 * 0.04));
  };
  const Box box{{0, 0, 0}, {1, 1, 1}};
  double prev = 1;
  const double bound[3] = {0.09, 0.027, 0.015};
  int level = 0;
  for (double s : {0.1, 0.05, 0.025}) {
    PointSetFit fit;
    fit.spacing_m = s;
    PointSetSpec spec;
    spec.particles = fitPointSet(f, box, fit);
    const auto m = makePointSetMedium(spec);
    Rng rng(3, 0);
    double e2 = 0, mean = 0;
    int n = 0;
    for (int k = 0; k < 4000; ++k) {
      const Vec3 x{0.2 + 0.6 * rng.uniform(), 0.2 + 0.6 * rng.uniform(), 0.2 + 0.6 * rng.uniform()};
      e2 += (m->sigmaT(x) - f(x)) * (m->sigmaT(x) - f(x));
      mean += f(x);
      ++n;
    }
    const double rms = std::sqrt(e2 / n) / (mean / n);
    std::printf("spacing %.3f m: %zu particles, RMS error %.3f%% of the mean\n", s, spec.particles.size(), 100 * rms);
    EXPECT_LT(rms, bound[level]) << s;
    EXPECT_LT(rms, prev / 1.6) << s;
    prev = rms;
    ++level;
  }
}

}  // namespace
}  // namespace sky::ref::strategy
