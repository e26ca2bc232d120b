#pragma once
// Small heterogeneous media shared by the strategy tests: a smooth 16^3 grid and a random
// particle set in the unit box (sigma_t up to ~4 m^-1: optical depths of a few along 1 m), and
// brute-force integrals along a ray to compare the estimators with.
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "reference/point_set_medium.h"
#include "reference/strategy_media.h"
#include "reference/strategy_optical_depth.h"

namespace sky::ref::strategy::test {

inline std::shared_ptr<const Medium> smoothGridMedium() {
  auto g = std::make_shared<DensityGrid>();
  g->nx = g->ny = g->nz = 16;
  g->lo = {0, 0, 0};
  g->hi = {1, 1, 1};
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i) {
        const double x = (i + 0.5) / 16, y = (j + 0.5) / 16, z = (k + 0.5) / 16;
        // A blob with empty corners (density exactly 0 there): empty-space skipping matters.
        const double r2 = (x - 0.5) * (x - 0.5) + (y - 0.45) * (y - 0.45) + (z - 0.55) * (z - 0.55);
        g->values.push_back(std::max(0.0, 1 - 4 * r2) * (0.75 + 0.25 * std::sin(9 * x + 5 * y) * std::cos(7 * z)));
      }
  GridSpec s;
  s.grid = g;
  s.sigma_scale = 4;
  s.albedo = 0.9;
  s.phase.kind = PhaseFunction::Kind::HenyeyGreenstein;
  s.phase.g = 0.5;
  return makeGridMedium(s);
}

inline std::vector<Particle> randomParticles(int n, std::uint64_t seed) {
  Rng rng(seed, 0);
  std::vector<Particle> p(static_cast<size_t>(n));
  for (Particle& q : p) {
    q.c = {0.2 + 0.6 * rng.uniform(), 0.2 + 0.6 * rng.uniform(), 0.2 + 0.6 * rng.uniform()};
    q.h = 0.1 + 0.2 * rng.uniform();
    q.m = 0.02 * rng.uniform() * q.h * q.h * q.h * 30;
  }
  return p;
}

inline std::shared_ptr<const Medium> randomPointSetMedium() {
  PointSetSpec s;
  s.particles = randomParticles(60, 11);
  s.sigma_scale = 1;
  s.albedo = 0.95;
  s.phase.kind = PhaseFunction::Kind::HenyeyGreenstein;
  s.phase.g = 0.3;
  return makePointSetMedium(s);
}

inline Vec3 unit(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}

// integral_ta^tb T(ta, t) sigma_t(t) g(t) dt and T(ta, tb) by the midpoint rule on n steps.
inline void bruteForceFlight(const Medium& m, const Ray& r, double ta, double tb, const std::function<double(double)>& g,
                             double& collide_g, double& escape, int n = 200000) {
  const double h = (tb - ta) / n;
  double tau = 0;
  collide_g = 0;
  for (int i = 0; i < n; ++i) {
    const double t = ta + (i + 0.5) * h;
    const double s = m.sigmaT(r.at(t));
    // T at the step's midpoint: tau to the step start plus half the step.
    collide_g += std::exp(-tau - 0.5 * s * h) * s * g(t) * h;
    tau += s * h;
  }
  escape = std::exp(-tau);
}

}  // namespace sky::ref::strategy::test
