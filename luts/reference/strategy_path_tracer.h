#pragma once
// The one path tracer every free-flight / transmittance pair of the strategy comparison runs in
// (docs/strategies.md), and the deterministic single-scattering truth.
//
// A path starts at the camera along its ray. At each vertex (a collision found by the free-flight
// sampler, or the Lambertian ground at the end of the ray) the weight takes the sampler's weight
// and the survival factor (sigma_s / sigma_t, or the ground albedo), next-event estimation adds
//   w E p(x, sun . d) T(x -> sun)      (medium; T from the transmittance estimator)
//   w E (n . sun) / pi T(x -> sun)     (ground),
// and the path goes on by phase-function (cosine) sampling with Russian roulette on the weight
// below 0.1 (no depth cap). The sun is collimated. Orders 1..max_orders are kept (a ground
// bounce is an order). Every sample is one path with its own random stream (seed, index), so the
// estimate depends on the seed and the sample count only. Majorant violations throw.
#include <cstdint>

#include "strategy_tracking.h"

namespace sky::ref::strategy {

struct Estimate {
  double value = 0, std_error = 0;
  long samples = 0;
  double cpu_seconds = 0;   // process CPU time (all threads) spent in the estimator
  double wall_seconds = 0;
  TrackStats stats;
  bool stopped_early = false;  // max_seconds reached before `samples`
};

struct RunOptions {
  long samples = 10000;
  std::uint64_t seed = 1;
  int threads = 0;
  double max_seconds = 0;   // > 0: stop at the first chunk boundary past this CPU time
  double rr_threshold = 0.1;
};

// One vertex of a random walk through the medium (the path tracer's and the photon tracer's):
// from `ray`, a free flight over the medium's extent (w *= the flight's weight), then a collision
// in the medium (survival sigma_s / sigma_t) or the Lambertian ground at the extent's end
// (survival: its albedo). False where the walk ends: the ray misses the medium, w drops to 0,
// or it escapes (or reaches a black ground).
struct WalkVertex {
  Vec3 x;
  bool surface = false;
  double survival = 0;  // the factor the weight takes for surviving the vertex
};
bool nextWalkVertex(const Medium& m, const FreeFlightSampler& flight, const Ray& ray, double& w, Rng& rng,
                    TrackStats& st, WalkVertex& v);
// The direction the walk leaves the vertex in: cosine-weighted about the ground's normal, or the
// medium's phase function about the incident direction d_in (cos theta first, then the azimuth).
Vec3 sampleWalkDirection(const Medium& m, const WalkVertex& v, const Vec3& d_in, Rng& rng);

// Process CPU time in seconds (CLOCK_PROCESS_CPUTIME_ID: every thread of the process).
double processCpuSeconds();

Estimate pathTrace(const RenderProblem& problem, const FreeFlightSampler& flight, const TransmittanceEstimator& shadow,
                   const RunOptions& options);

// Transmittance of the camera ray over the medium's extent (0 if it ends on the ground).
Estimate transmittanceAlongCamera(const RenderProblem& problem, const TransmittanceEstimator& estimator,
                                  const RunOptions& options);

// Single scattering (order 1) of the problem by deterministic quadrature: 8-point Gauss-Legendre
// on every piece of Medium::quadraturePieces of the camera ray (split `refine` times), the view
// and sun transmittances exact (strategy_optical_depth.h), the ground term if the ray ends on
// it; value Q(refine + 1), error |Q(refine + 1) - Q(refine)| (step halving).
struct QuadratureEstimate {
  double value = 0, error = 0;
  double cpu_seconds = 0;
};
QuadratureEstimate singleScatteringQuadrature(const RenderProblem& problem, int refine = 0, int threads = 0);

}  // namespace sky::ref::strategy
