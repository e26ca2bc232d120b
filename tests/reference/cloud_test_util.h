#pragma once
// Shared by the fast and slow cloud reference tests: the random-segment majorant check.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "reference/cloud_field.h"
#include "reference/rng.h"

namespace sky::ref {

struct MajorantCheck {
  int violations = 0, nonzero = 0;
  double mean_ratio = 0;  // mean sigma_t / sigma_maj where sigma_maj > 0
};

// `samples` random segments (up to 600 m, any direction, around the layer, 100 km wide), one
// random point on each: sigma_t(point) <= majorant(segment) must hold for every one.
inline MajorantCheck checkMajorantOnRandomSegments(const CloudField& f, int samples, std::uint64_t seed) {
  Rng rng(seed, 0);
  MajorantCheck c;
  double ratio_sum = 0;
  const double bottom = f.params().bottom_m, top = f.params().top_m;
  for (int k = 0; k < samples; ++k) {
    const Vec3 a{rng.uniform() * 1e5 - 5e4, rng.uniform() * 1e5 - 5e4,
                 bottom - 200 + rng.uniform() * (top - bottom + 400)};
    const double len = rng.uniform() * 600;
    const double cz = 2 * rng.uniform() - 1, phi = 2 * std::numbers::pi * rng.uniform(), sz = std::sqrt(1 - cz * cz);
    const Vec3 d{sz * std::cos(phi), sz * std::sin(phi), cz};
    const Vec3 b{a.x + len * d.x, a.y + len * d.y, a.z + len * d.z};
    const double maj = f.majorant(a, b);
    const double t = rng.uniform() * len;
    const double sigma = f.sigmaT({a.x + t * d.x, a.y + t * d.y, a.z + t * d.z});
    if (sigma > maj) ++c.violations;
    if (maj > 0) {
      ratio_sum += sigma / maj;
      ++c.nonzero;
    }
  }
  c.mean_ratio = c.nonzero > 0 ? ratio_sum / c.nonzero : 0;
  return c;
}

}  // namespace sky::ref
