#pragma once
// Transport along a ray through the cloud shell (cloud_field.h): where the ray is inside the
// shell, a piecewise-constant majorant along it (empty-space skipping), and the three estimators
// built on it:
//   - delta (Woodcock) tracking: an unbiased free flight, collision density sigma_t T;
//   - ratio tracking: an unbiased transmittance estimate prod (1 - sigma_t / sigma_maj) over the
//     tentative collisions, with Russian roulette once it is small;
//   - deterministic optical depth by composite 2-point Gauss-Legendre quadrature in sub-steps of
//     at most `step_m` (the "exact" transmittance of the single-scattering reference; its error
//     is measured by step halving in the tests).
// Every tentative collision checks sigma_t <= sigma_maj and counts violations; the image
// renderer throws if any occurred (an underestimated majorant biases delta tracking silently).
#include <cstdint>
#include <vector>

#include "cloud_field.h"
#include "rng.h"

namespace sky::ref {

struct TrackingStats {
  std::int64_t tentative_collisions = 0;  // majorant events (delta and ratio tracking)
  std::int64_t density_evaluations = 0;   // all sigma_t evaluations (quadrature included)
  std::int64_t violations = 0;            // sigma_t > sigma_maj at a tentative collision
  double worst_violation_ratio = 0;       // max sigma_t / sigma_maj among violations
  void merge(const TrackingStats& o);
};

// The parts of the ray o + t d (|d| = 1), 0 <= t <= t_max, inside the shell
// bottom_m <= h <= top_m: at most two intervals (a ray can cross the inner sphere).
struct ShellIntervals {
  int count = 0;
  double t0[2] = {0, 0}, t1[2] = {0, 0};
};
ShellIntervals shellIntervals(const CloudField& field, const Vec3& o, const Vec3& d, double t_max = 1e300);
// The ray from o along d hits the ground sphere (h = 0) ahead.
bool hitsGround(const CloudField& field, const Vec3& o, const Vec3& d);

struct MajorantSegment {
  double t0 = 0, t1 = 0, sigma_maj = 0;
};

// Yields majorant segments in order along the ray: each shell interval cut into equal pieces of
// at most max_piece_m, each with the field's majorant of its chord (0 where no cloud can be).
class MajorantIterator {
 public:
  MajorantIterator(const CloudField& field, const Vec3& o, const Vec3& d, double max_piece_m, double t_max = 1e300);
  bool next(MajorantSegment& seg);

 private:
  const CloudField& field_;
  Vec3 o_, d_;
  double max_piece_;
  ShellIntervals shell_;
  int interval_ = 0;
  double t_ = 0;
};

struct TrackingOptions {
  double max_piece_m = 250;        // majorant segment length
  double rr_transmittance = 0.05;  // ratio tracking: roulette below this transmittance
};

struct FreeFlight {
  bool collided = false;
  double t = 0;
  Vec3 position;
};
// Delta tracking: samples a real collision with density sigma_t(t) T(0, t); collided = false
// when the ray leaves the shell for good (probability T to infinity).
FreeFlight deltaTrack(const CloudField& field, const Vec3& o, const Vec3& d, Rng& rng, const TrackingOptions& opt,
                      TrackingStats& stats);
// Ratio tracking estimate of T(o -> infinity along d), unbiased, in [0, 1].
double ratioTrackTransmittance(const CloudField& field, const Vec3& o, const Vec3& d, Rng& rng,
                               const TrackingOptions& opt, TrackingStats& stats);

// Cumulative optical depth along the ray at sub-step ends: tau(t_k) for increasing t_k, with
// sigma_t taken constant inside each sub-step for inversion. Stops once tau > tau_stop (the rest
// of the ray is then dark to exp(-tau_stop)); truncated is true in that case.
struct OpticalDepthTable {
  std::vector<double> t, tau;  // t[0] = start of the first non-empty sub-step
  bool truncated = false;
  double total() const { return tau.empty() ? 0.0 : tau.back(); }
  // The t where tau(t) = target (0 <= target <= total()), linear within a sub-step.
  double distanceAt(double target) const;
};
OpticalDepthTable opticalDepthTable(const CloudField& field, const Vec3& o, const Vec3& d, double step_m,
                                    double tau_stop, const TrackingOptions& opt, TrackingStats& stats);
// Total optical depth to infinity (to tau_stop), same quadrature without storing the table.
double opticalDepthToInfinity(const CloudField& field, const Vec3& o, const Vec3& d, double step_m, double tau_stop,
                              const TrackingOptions& opt, TrackingStats& stats);

}  // namespace sky::ref
