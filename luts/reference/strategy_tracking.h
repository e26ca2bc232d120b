#pragma once
// Free-flight samplers and transmittance estimators, each behind one interface so the strategy
// comparison (docs/strategies.md) can swap them in the same path tracer.
//
// A free flight from ta along the ray either collides at t in (ta, tb) or escapes past tb. Its
// weight is the ratio of the true event density to the sampled one, so that any sampler gives
// an unbiased path weight where it is exact:
//   collided: T(ta, t) sigma_t(t) / p(t),   escaped: T(ta, tb) / P(escape).
// Samplers:
//   uniform      (the theory's "choose randomly"): collide with the exact probability
//                P_c = 1 - T(ta, tb), at t uniform on [ta, tb] (pdf P_c / (tb - ta)), weight
//                T(ta, t) sigma_t(t) (tb - ta) / P_c with T exact; escape with weight 1.
//   analytic     ("taking extinction into account"): tau(ta, t) = -ln(1 - xi), inverted in
//                closed form where the medium has it, numerically otherwise; weight 1.
//   march        (ray marching): tau accumulated by the midpoint rule with a fixed step or an
//                adaptive one (step doubling: |M2 - M1| / 3 <= tolerance per step), the target
//                found within a step by linear interpolation; weight 1 as if exact: biased.
//   delta        (Woodcock tracking) against a MajorantSource: tentative collisions of the
//                majorant process (exponential segments inverted in closed form), each real
//                with probability sigma_t / sigma_hi; per channel, the earliest wins; weight 1.
// Transmittance estimators: exact (quadrature), march (fixed / adaptive), track-length (delta
// tracking's 0/1), ratio tracking T = prod (1 - sigma_t / sigma_hi) and residual ratio tracking
// (Novak et al. 2014) T = exp(-integral sigma_lo) prod (1 - (sigma_t - sigma_lo) / sigma_r),
// sigma_r = sigma_hi - sigma_lo on constant segments (sigma_hi on exponential ones); both with
// Russian roulette below T = 0.05 (unbiased).
// Every tracked event checks sigma_lo <= sigma_t <= sigma_hi (relative slack 1e-9) and counts
// violations in TrackStats; the runners throw on any (a majorant below the density biases
// delta tracking silently, DESIGN.md section 9).
#include <memory>
#include <string>

#include "strategy_majorants.h"
#include "strategy_optical_depth.h"

namespace sky::ref::strategy {

struct Flight {
  bool collided = false;
  double t = 0;
  double weight = 1;
};

class FreeFlightSampler {
 public:
  virtual ~FreeFlightSampler() = default;
  virtual std::string name() const = 0;
  virtual bool unbiased() const = 0;
  virtual Flight sample(const Medium& m, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const = 0;
  virtual size_t memoryBytes() const { return 0; }  // of its majorant structure
};

class TransmittanceEstimator {
 public:
  virtual ~TransmittanceEstimator() = default;
  virtual std::string name() const = 0;
  virtual bool unbiased() const = 0;
  virtual double estimate(const Medium& m, const Ray& ray, double ta, double tb, Rng& rng, TrackStats& st) const = 0;
  virtual size_t memoryBytes() const { return 0; }
};

struct MarchOptions {
  bool adaptive = false;
  double step_m = 100;        // fixed step; adaptive: the first trial step
  double tolerance = 1e-3;    // adaptive: optical-depth error per step
  double min_step_m = 1e-3, max_step_m = 1e30;
};

// tau by marching over the medium's support in [ta, tb] (Medium::supportIntervals); stops at
// `target` (t_hit set, the return value is target) or returns the total (t_hit = +inf).
double marchOpticalDepth(const Medium& m, const Ray& ray, double ta, double tb, double target,
                         const MarchOptions& opt, TrackStats& st, double& t_hit);

std::unique_ptr<FreeFlightSampler> makeUniformFlight(const QuadratureOptions& q = {});
std::unique_ptr<FreeFlightSampler> makeAnalyticFlight(const QuadratureOptions& q = {});
std::unique_ptr<FreeFlightSampler> makeMarchFlight(const MarchOptions& o);
std::unique_ptr<FreeFlightSampler> makeDeltaFlight(std::shared_ptr<const MajorantSource> source);

std::unique_ptr<TransmittanceEstimator> makeExactTransmittance(const QuadratureOptions& q = {});
std::unique_ptr<TransmittanceEstimator> makeMarchTransmittance(const MarchOptions& o);
std::unique_ptr<TransmittanceEstimator> makeTrackLengthTransmittance(std::shared_ptr<const MajorantSource> source);
std::unique_ptr<TransmittanceEstimator> makeRatioTransmittance(std::shared_ptr<const MajorantSource> source,
                                                               bool residual);

}  // namespace sky::ref::strategy
