#include "cloud_tracking.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"

namespace sky::ref {

namespace {

Vec3 along(const Vec3& o, double t, const Vec3& d) { return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z}; }

// (r, mu) of the ray at its origin, for the (r, mu) sphere intersections of geometry.h.
void radiusAndCosine(const CloudField& field, const Vec3& o, const Vec3& d, double& r, double& mu) {
  const double R = field.params().planet_radius_m;
  const Vec3 oc{o.x, o.y, o.z + R};
  r = std::sqrt(oc.x * oc.x + oc.y * oc.y + oc.z * oc.z);
  mu = (oc.x * d.x + oc.y * d.y + oc.z * d.z) / r;
}

// sigma_t at a tentative collision or quadrature node, checked against the majorant.
double checkedSigma(const CloudField& field, const Vec3& p, double sigma_maj, TrackingStats& stats) {
  const double sigma = field.sigmaT(p);
  ++stats.density_evaluations;
  if (sigma > sigma_maj) {
    ++stats.violations;
    stats.worst_violation_ratio = std::max(stats.worst_violation_ratio, sigma / std::max(sigma_maj, 1e-300));
  }
  return sigma;
}

// Distance to the ground ahead, or +inf.
double groundDistance(const CloudField& field, const Vec3& o, const Vec3& d) {
  double r = 0, mu = 0;
  radiusAndCosine(field, o, d, r, mu);
  const SphereHit g = intersectSphereFromAltitude(r, mu, field.params().planet_radius_m, field.altitude(o));
  if (g.hit && g.t_far > 0) return std::max(g.t_near, 0.0);
  return 1e300;
}

}  // namespace

void TrackingStats::merge(const TrackingStats& o) {
  tentative_collisions += o.tentative_collisions;
  density_evaluations += o.density_evaluations;
  violations += o.violations;
  worst_violation_ratio = std::max(worst_violation_ratio, o.worst_violation_ratio);
}

bool hitsGround(const CloudField& field, const Vec3& o, const Vec3& d) { return groundDistance(field, o, d) < 1e300; }

ShellIntervals shellIntervals(const CloudField& field, const Vec3& o, const Vec3& d, double t_max) {
  const CloudParams& c = field.params();
  const double Rg = c.planet_radius_m;
  double r = 0, mu = 0;
  radiusAndCosine(field, o, d, r, mu);
  const double h = field.altitude(o);
  ShellIntervals out;
  // The ground ends the ray: the line through the planet must not re-enter the shell beyond it.
  t_max = std::min(t_max, groundDistance(field, o, d));
  const SphereHit top = intersectSphereFromAltitude(r, mu, Rg + c.top_m, h - c.top_m);
  if (!top.hit) return out;
  const double a = std::max(top.t_near, 0.0), b = std::min(top.t_far, t_max);
  if (!(a < b)) return out;
  const SphereHit bottom = intersectSphereFromAltitude(r, mu, Rg + c.bottom_m, h - c.bottom_m);
  auto push = [&](double t0, double t1) {
    if (t0 < t1) {
      out.t0[out.count] = t0;
      out.t1[out.count] = t1;
      ++out.count;
    }
  };
  if (!bottom.hit || !(bottom.t_near < bottom.t_far)) {
    push(a, b);
  } else {  // inside the top sphere minus inside the bottom sphere
    push(a, std::min(b, bottom.t_near));
    push(std::max(a, bottom.t_far), b);
  }
  return out;
}

MajorantIterator::MajorantIterator(const CloudField& field, const Vec3& o, const Vec3& d, double max_piece_m,
                                   double t_max)
    : field_(field), o_(o), d_(d), max_piece_(max_piece_m), shell_(shellIntervals(field, o, d, t_max)) {
  if (shell_.count > 0) t_ = shell_.t0[0];
}

bool MajorantIterator::next(MajorantSegment& seg) {
  while (interval_ < shell_.count) {
    const double a = shell_.t0[interval_], b = shell_.t1[interval_];
    if (t_ < a) t_ = a;
    if (t_ >= b) {
      ++interval_;
      continue;
    }
    // Equal pieces of at most max_piece_m over the interval.
    const double pieces = std::ceil((b - a) / max_piece_);
    const double len = (b - a) / pieces;
    seg.t0 = t_;
    seg.t1 = std::min(b, t_ + len);
    if (b - seg.t1 < 1e-9 * len) seg.t1 = b;  // no sliver at the end of the interval
    seg.sigma_maj = field_.majorant(along(o_, seg.t0, d_), along(o_, seg.t1, d_));
    t_ = seg.t1;
    return true;
  }
  return false;
}

FreeFlight deltaTrack(const CloudField& field, const Vec3& o, const Vec3& d, Rng& rng, const TrackingOptions& opt,
                      TrackingStats& stats) {
  MajorantIterator it(field, o, d, opt.max_piece_m);
  MajorantSegment seg;
  while (it.next(seg)) {
    if (seg.sigma_maj <= 0) continue;  // empty space: skipped without a sample
    double t = seg.t0;
    for (;;) {
      // Memoryless: a flight crossing the segment end restarts there with the next majorant.
      t -= std::log1p(-rng.uniform()) / seg.sigma_maj;
      if (t >= seg.t1) break;
      ++stats.tentative_collisions;
      const Vec3 p = along(o, t, d);
      const double sigma = checkedSigma(field, p, seg.sigma_maj, stats);
      if (rng.uniform() * seg.sigma_maj < sigma) return {true, t, p};
    }
  }
  return {};
}

double ratioTrackTransmittance(const CloudField& field, const Vec3& o, const Vec3& d, Rng& rng,
                               const TrackingOptions& opt, TrackingStats& stats) {
  MajorantIterator it(field, o, d, opt.max_piece_m);
  MajorantSegment seg;
  double T = 1;
  while (it.next(seg)) {
    if (seg.sigma_maj <= 0) continue;
    double t = seg.t0;
    for (;;) {
      t -= std::log1p(-rng.uniform()) / seg.sigma_maj;
      if (t >= seg.t1) break;
      ++stats.tentative_collisions;
      T *= 1 - checkedSigma(field, along(o, t, d), seg.sigma_maj, stats) / seg.sigma_maj;
      if (T < opt.rr_transmittance) {
        // Russian roulette: survive with probability T / threshold carrying the threshold, so
        // the expectation is unchanged and dark shadow rays stop early.
        if (!(rng.uniform() * opt.rr_transmittance < T)) return 0;
        T = opt.rr_transmittance;
      }
    }
  }
  return T;
}

namespace {

// Composite 2-point Gauss-Legendre over the majorant segments: calls emit(t_end, tau) after each
// sub-step and begin(t_start, tau) before each non-empty segment. Returns the total tau (up to
// the first sub-step that passes tau_stop) and whether it stopped early.
template <class Begin, class Emit>
double integrateOpticalDepth(const CloudField& field, const Vec3& o, const Vec3& d, double step_m, double tau_stop,
                             const TrackingOptions& opt, TrackingStats& stats, bool& truncated, Begin&& begin,
                             Emit&& emit) {
  const double gl = 0.5 / std::sqrt(3.0);  // nodes at m +- h / (2 sqrt 3), weights h / 2
  MajorantIterator it(field, o, d, opt.max_piece_m);
  MajorantSegment seg;
  double tau = 0;
  truncated = false;
  while (it.next(seg)) {
    if (seg.sigma_maj <= 0) continue;
    begin(seg.t0, tau);
    const double len = seg.t1 - seg.t0;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
    const double h = len / n;
    for (int k = 0; k < n; ++k) {
      const double m = seg.t0 + (k + 0.5) * h;
      const double s1 = checkedSigma(field, along(o, m - gl * h, d), seg.sigma_maj, stats);
      const double s2 = checkedSigma(field, along(o, m + gl * h, d), seg.sigma_maj, stats);
      tau += 0.5 * h * (s1 + s2);
      emit(k + 1 == n ? seg.t1 : seg.t0 + (k + 1) * h, tau);
      if (tau > tau_stop) {
        truncated = true;
        return tau;
      }
    }
  }
  return tau;
}

}  // namespace

double OpticalDepthTable::distanceAt(double target) const {
  if (t.empty()) return 0;
  // First node with tau > target; the sub-step before it has a positive optical depth.
  const auto k = static_cast<size_t>(std::upper_bound(tau.begin(), tau.end(), target) - tau.begin());
  if (k == 0) return t.front();
  if (k >= tau.size()) return t.back();
  const double f = (target - tau[k - 1]) / (tau[k] - tau[k - 1]);
  return t[k - 1] + f * (t[k] - t[k - 1]);
}

OpticalDepthTable opticalDepthTable(const CloudField& field, const Vec3& o, const Vec3& d, double step_m,
                                    double tau_stop, const TrackingOptions& opt, TrackingStats& stats) {
  OpticalDepthTable table;
  integrateOpticalDepth(
      field, o, d, step_m, tau_stop, opt, stats, table.truncated,
      [&](double t0, double tau) {
        if (table.t.empty() || table.t.back() < t0) {
          table.t.push_back(t0);
          table.tau.push_back(tau);
        }
      },
      [&](double t1, double tau) {
        table.t.push_back(t1);
        table.tau.push_back(tau);
      });
  return table;
}

double opticalDepthToInfinity(const CloudField& field, const Vec3& o, const Vec3& d, double step_m, double tau_stop,
                              const TrackingOptions& opt, TrackingStats& stats) {
  bool truncated = false;
  return integrateOpticalDepth(field, o, d, step_m, tau_stop, opt, stats, truncated, [](double, double) {},
                               [](double, double) {});
}

}  // namespace sky::ref
