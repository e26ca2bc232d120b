#pragma once
// Unbiased spectral Monte Carlo path tracer in the spherical-shell atmosphere with a Lambertian
// ground (DESIGN.md section 7). Each wavelength is traced by its own independent paths (no hero
// wavelength), so every wavelength gets its own mean and standard error.
//
// Per sample and wavelength:
//  1. the view ray's in-scattering point is importance-sampled along the whole ray inside the
//     shell (a forced collision: pdf q(t) piecewise constant, proportional to sigma_s T of a
//     1024-interval table of the view ray), weighted T^(0,t) sigma_s(t) / q(t) with T^ from
//     residual ratio tracking, so no sample is wasted on rays that would not collide; when the
//     view ray ends on the ground, the ground point is also taken, with weight T^(0, t_ground);
//  2. at every scattering vertex (medium or ground): next-event estimation towards a direction
//     drawn uniformly in the sun's disc (radiance E_sun / solid angle, so NEE scores
//     E_sun p T^), with the shadow ray's transmittance by residual ratio tracking;
//  3. the path continues: phase-function (mixture over components by sigma_s) or cosine
//     sampling at the ground, then delta tracking to the next collision; survival weighting
//     (w *= sigma_s / sigma_t, ground: w *= albedo) and Russian roulette; no depth cap.
// `max_orders` = N keeps the light scattered 1..N times (a ground reflection is one order, as
// in Bruneton's orders): order 1 is single scattering, including the sun reflected once by the
// ground. Radiance excludes the direct solar disc but includes the light reflected by the ground
// at the end of the view ray.
#include <cstdint>
#include <vector>

#include "atmosphere.h"

namespace sky::ref {

struct PathTraceOptions {
  long samples = 100000;          // maximum number of samples (each one path per wavelength)
  unsigned long long seed = 1;
  int max_orders = -1;            // -1: all orders
  double target_rel_error = 0;    // 0: off; else stop once every wavelength's SE/mean is below
  int threads = 0;                // 0: std::thread::hardware_concurrency()
  bool progress = false;          // progress lines on stderr
  double majorant_scale = 1;      // test hook only: < 1 makes majorants too small on purpose
  bool shadow_forcing = true;     // forced, sun-aware collisions from vertices in the umbra
                                  // (shadow_forcing.h); false: delta tracking everywhere
};

struct RadianceEstimate {
  std::vector<double> radiance;   // W m^-2 sr^-1 nm^-1, per wavelength
  std::vector<double> std_error;  // standard error of each radiance
  std::vector<double> transmittance;  // of the view ray to the top (0 where it hits the ground)
  long paths = 0;                 // samples taken (per wavelength)
  long majorant_violations = 0;   // always 0 in a returned estimate (else it throws)
  long tentative_collisions = 0;  // majorant events examined, for cost reporting
};

// Throws std::invalid_argument for bad options or a query outside the geometry, and
// std::runtime_error if any tentative collision found the density above its majorant (the
// estimate would be biased).
RadianceEstimate pathTraceRadiance(const Atmosphere& atmosphere, const ViewQuery& query,
                                   const PathTraceOptions& options);

}  // namespace sky::ref
