#pragma once
// Plane-parallel slab mode of the Monte Carlo path tracer: a homogeneous slab of optical
// thickness tau (infinite: semi-infinite medium) with single-scattering albedo omega and a phase
// function, lit by a collimated beam at cosine mu0 onto its top, black (non-reflecting)
// boundaries. Distances are in optical depth, so only tau, omega and the phase function matter.
// Uses the same collision, survival/roulette and phase sampling code as the spherical tracer.
//
// Outputs, all per unit incident flux mu0 F (F = beam irradiance normal to the beam):
//   reflectance R and diffuse transmittance T_d: fractions of the incident flux leaving the top /
//   the bottom after >= 1 scattering; direct transmittance T_0 = exp(-tau/mu0) (unscattered).
//   Intensities at |mu| in `mu_out`: I(mu)/(mu0 F), azimuthally averaged, in sr^-1, reflected
//   (upwards at the top) and diffusely transmitted (downwards at the bottom), normalised so that
//   R = 2 pi integral_0^1 I_up(mu)/(mu0 F) mu dmu. (van de Hulst's reflection function is
//   pi I/(mu0 F).) Estimated by the local (next-event) estimator at every collision, with a
//   uniformly random relative azimuth, which is unbiased for the azimuthal mean.
#include <cstdint>
#include <vector>

#include "phase.h"

namespace sky::ref {

struct SlabProblem {
  double tau = 1;          // optical thickness; +infinity = semi-infinite
  double albedo = 1;       // single-scattering albedo omega
  PhaseFunction phase;
  double mu0 = 1;          // cosine of the incidence angle from the inward normal, (0, 1]
  std::vector<double> mu_out;  // cosines (0, 1] at which intensities are wanted
};

struct SlabOptions {
  long samples = 100000;   // photon paths
  std::uint64_t seed = 1;
  int max_orders = -1;     // -1: all orders; N: only light scattered 1..N times
  int threads = 0;         // 0: std::thread::hardware_concurrency()
  bool progress = false;   // progress lines on stderr
};

struct SlabEstimate {
  double reflectance = 0, reflectance_se = 0;
  double diffuse_transmittance = 0, diffuse_transmittance_se = 0;
  double direct_transmittance = 0, direct_transmittance_se = 0;
  std::vector<double> reflected_intensity, reflected_intensity_se;
  std::vector<double> transmitted_intensity, transmitted_intensity_se;
  long paths = 0;
};

// Throws std::invalid_argument naming the field and its range.
void validateSlabProblem(const SlabProblem& problem);
SlabEstimate pathTraceSlab(const SlabProblem& problem, const SlabOptions& options);

// Infinite homogeneous medium (no boundaries), for the furnace and event-count checks.
//  - radiance_ratio: radiance at a point for a uniform isotropic volume source of emission
//    coefficient epsilon, divided by the exact answer epsilon / sigma_a (so it must be 1), by
//    the collision estimator with survival weighting and Russian roulette;
//  - mean_scatterings: analog walk (absorbed with probability 1 - omega at each collision); the
//    exact mean is omega / (1 - omega).
struct InfiniteMediumEstimate {
  double radiance_ratio = 0, radiance_ratio_se = 0;
  double mean_scatterings = 0, mean_scatterings_se = 0;
  long paths = 0;
};
InfiniteMediumEstimate pathTraceInfiniteMedium(double albedo, const PhaseFunction& phase,
                                               const SlabOptions& options);

}  // namespace sky::ref
