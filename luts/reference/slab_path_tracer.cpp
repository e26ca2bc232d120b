#include "slab_path_tracer.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "mc_common.h"

namespace sky::ref {
namespace {

using mc::Tally;

// Channels of the slab tally.
enum : size_t { kR = 0, kTd = 1, kT0 = 2, kFirstIntensity = 3 };

// The roulette threshold on the throughput: survival-weighted paths carry w = omega^n after n
// collisions; below 0.1 they are rouletted (so thick albedo-1 slabs, where w stays 1, are never
// cut: there is no depth cap).
constexpr double kRouletteThreshold = 0.1;

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// cos of the angle between direction d (z: cosine to the downward normal) and an outgoing
// direction of z-cosine oz at relative azimuth phi.
double cosBetween(const Vec3& d, double oz, double phi) {
  const double sd = std::sqrt(std::max(0.0, 1 - d.z * d.z));
  const double so = std::sqrt(std::max(0.0, 1 - oz * oz));
  return d.z * oz + sd * so * std::cos(phi);
}

}  // namespace

void validateSlabProblem(const SlabProblem& p) {
  if (!(p.tau >= 0)) throw std::invalid_argument("tau must be >= 0, got " + std::to_string(p.tau));
  if (!(p.albedo >= 0 && p.albedo <= 1))
    throw std::invalid_argument("albedo must be in [0, 1], got " + std::to_string(p.albedo));
  if (!(p.mu0 > 0 && p.mu0 <= 1))
    throw std::invalid_argument("mu0 must be in (0, 1], got " + std::to_string(p.mu0));
  for (double m : p.mu_out)
    if (!(m > 0 && m <= 1))
      throw std::invalid_argument("mu must be in (0, 1], got " + std::to_string(m));
  validatePhase(p.phase);
}

// One photon history in optical-depth units. z is the optical depth below the top (0 at the
// top, tau at the bottom), d.z the direction cosine to the downward normal. Free paths are
// exponential (the slab is homogeneous, so the optical depth inverts exactly: s = -ln(1 - u)).
// At each collision: local estimates of the intensities, then survival weighting w *= omega,
// Russian roulette and a new direction from the phase function.
SlabEstimate pathTraceSlab(const SlabProblem& problem, const SlabOptions& options) {
  validateSlabProblem(problem);
  const size_t n_mu = problem.mu_out.size();
  const size_t channels = kFirstIntensity + 2 * n_mu;
  const double tau = problem.tau;
  const double omega = problem.albedo;
  const PhaseFunction& phase = problem.phase;
  const int max_orders = options.max_orders;
  const double two_pi = 2 * std::numbers::pi;

  auto body = [&](long first, long last, Tally& tally) {
    std::vector<double> contrib(channels);
    for (long i = first; i < last; ++i) {
      Rng rng(options.seed, static_cast<std::uint64_t>(i));
      std::fill(contrib.begin(), contrib.end(), 0.0);
      double z = 0, w = 1;
      Vec3 d{std::sqrt(std::max(0.0, 1 - problem.mu0 * problem.mu0)), 0, problem.mu0};
      int order = 0;
      for (;;) {
        const double s = -std::log1p(-rng.uniform());  // optical path to the next collision
        const double z_next = z + s * d.z;
        if (z_next <= 0) {  // leaves through the top
          contrib[kR] += w;
          break;
        }
        if (z_next >= tau) {  // leaves through the bottom
          contrib[order == 0 ? kT0 : kTd] += w;
          break;
        }
        z = z_next;
        // Light of order max_orders already escaped with its last direction; this collision
        // would start order max_orders + 1.
        if (max_orders >= 0 && order >= max_orders) break;
        ++order;
        // Local estimate: the light scattered here into direction (|mu|, random phi) reaches
        // the boundary with transmittance exp(-depth/|mu|); per unit area it spreads over 1/|mu|.
        for (size_t k = 0; k < n_mu; ++k) {
          const double mu = problem.mu_out[k];
          const double phi = two_pi * rng.uniform();
          contrib[kFirstIntensity + k] +=
              w * omega * evalPhase(phase, cosBetween(d, -mu, phi)) * std::exp(-z / mu) / mu;
          if (std::isfinite(tau)) {
            const double phi_t = two_pi * rng.uniform();
            contrib[kFirstIntensity + n_mu + k] += w * omega *
                                                   evalPhase(phase, cosBetween(d, mu, phi_t)) *
                                                   std::exp(-(tau - z) / mu) / mu;
          }
        }
        w *= omega;
        if (!mc::russianRoulette(w, kRouletteThreshold, rng)) break;
        const double cos_theta = samplePhaseCos(phase, rng.uniform(), rng.uniform());
        d = mc::rotateAbout(d, cos_theta, two_pi * rng.uniform());
      }
      for (size_t c = 0; c < channels; ++c) tally.add(c, contrib[c]);
    }
  };
  long reported = 0;
  auto done = [&](const Tally& t) {
    if (options.progress && t.n - reported >= options.samples / 10) {
      reported = t.n;
      std::fprintf(stderr, "slab: %ld / %ld paths, R = %.6f +- %.6f\n", t.n, options.samples,
                   t.mean(kR), t.stdError(kR));
    }
    return false;
  };
  const Tally t = mc::runChunked(options.samples, 4096, threadCount(options.threads), channels,
                                 body, done);
  SlabEstimate e;
  e.paths = t.n;
  e.reflectance = t.mean(kR);
  e.reflectance_se = t.stdError(kR);
  e.diffuse_transmittance = t.mean(kTd);
  e.diffuse_transmittance_se = t.stdError(kTd);
  e.direct_transmittance = t.mean(kT0);
  e.direct_transmittance_se = t.stdError(kT0);
  for (size_t k = 0; k < n_mu; ++k) {
    e.reflected_intensity.push_back(t.mean(kFirstIntensity + k));
    e.reflected_intensity_se.push_back(t.stdError(kFirstIntensity + k));
    e.transmitted_intensity.push_back(t.mean(kFirstIntensity + n_mu + k));
    e.transmitted_intensity_se.push_back(t.stdError(kFirstIntensity + n_mu + k));
  }
  return e;
}

InfiniteMediumEstimate pathTraceInfiniteMedium(double albedo, const PhaseFunction& phase,
                                               const SlabOptions& options) {
  if (!(albedo >= 0 && albedo < 1))
    throw std::invalid_argument("albedo must be in [0, 1) for an infinite medium, got " +
                                std::to_string(albedo));
  validatePhase(phase);
  // Units: sigma_t = 1, epsilon = 1, so the exact radiance is 1 / (1 - omega).
  const double exact = 1 / (1 - albedo);
  auto body = [&](long first, long last, Tally& tally) {
    for (long i = first; i < last; ++i) {
      Rng rng(options.seed, static_cast<std::uint64_t>(i));
      // Collision estimator of L = integral T (epsilon + sigma_s integral p L): every collision
      // (reached with weight w) scores w epsilon / sigma_t, then w *= omega.
      double w = 1, radiance = 0;
      Vec3 d{0, 0, 1};
      for (;;) {
        radiance += w;
        w *= albedo;
        if (!mc::russianRoulette(w, kRouletteThreshold, rng)) break;
        d = mc::rotateAbout(d, samplePhaseCos(phase, rng.uniform(), rng.uniform()),
                            2 * std::numbers::pi * rng.uniform());
      }
      // Analog walk: scatter with probability omega, else absorbed.
      long scatterings = 0;
      while (rng.uniform() < albedo) ++scatterings;
      tally.add(0, radiance / exact);
      tally.add(1, double(scatterings));
    }
  };
  const Tally t = mc::runChunked(options.samples, 4096, threadCount(options.threads), 2, body,
                                 nullptr);
  InfiniteMediumEstimate e;
  e.paths = t.n;
  e.radiance_ratio = t.mean(0);
  e.radiance_ratio_se = t.stdError(0);
  e.mean_scatterings = t.mean(1);
  e.mean_scatterings_se = t.stdError(1);
  return e;
}

}  // namespace sky::ref
