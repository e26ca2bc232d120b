#pragma once
// Forced, sun-aware collisions for path vertices in the planet's shadow (the path tracer's
// twilight strategy).
//
// In twilight the light at a shadowed point comes from the part of the atmosphere the sun still
// reaches, often hundreds of kilometres away and high up, where the density is low. Delta
// tracking from a shadowed vertex must first pick a direction that crosses that lit part and then
// collide there, with probability ~ integral sigma_s T over the lit piece (1e-3..1e-2): the
// estimate is a sum of rare large contributions, its sample variance converges slowly and
// underestimates the error for a long time (at sun zenith 102 deg, 5e4 paths gave 50-100%
// standard errors; at 108 deg one path in 5e4 scored).
//
// So a vertex whose sun is entirely below its horizon, and whose next segment (after phase or
// cosine sampling) leaves the umbra, samples its next collision from a tabulated pdf instead
// (a forced collision, as the view ray's first vertex does):
//   q(t) ~ 1e-3 / K + (1/2) sigma_s T~ / sum + (1/2) sigma_s T~ T~_sun / sum_sun  on K intervals,
// with T~ the midpoint-rule transmittance along the segment and T~_sun an approximate
// transmittance to the sun (the planet's penumbra as a linear ramp in mu_s across the disc, the
// optical depth from a column table). The pdf only shapes the sampling: the weight of a collision
// at t is T(0, t) sigma_s(t) / q(t) with T by ratio tracking, so the estimate stays unbiased.
// Where the segment ends on the ground, the ground is chosen with probability P_g (its
// approximate transmittance, clamped to [0.05, 0.95]) and weighted 1 / P_g, the medium 1 / (1 - P_g).
// Which strategy a vertex uses depends only on the vertex and the sampled direction, so the
// mixture of strategies is unbiased too.
#include <memory>
#include <vector>

#include "atmosphere.h"
#include "atmosphere_tables.h"

namespace sky::ref {

class ShadowForcing {
 public:
  // sigma_t[c][l]: extinction of component c at unit density, per wavelength.
  ShadowForcing(const Atmosphere& atm, const std::vector<std::vector<double>>& sigma_t, int threads);

  // The whole solar disc is below the horizon seen from radius r (sun cosine mu_s there).
  bool inUmbra(double r, double mu_s) const;
  // Approximate disc-averaged transmittance to the sun from (r, mu_s), wavelength l (0 in the umbra).
  double sunTransmittance(size_t l, double r, double mu_s) const;
  // Whether any point of the segment x + t d, t in [0, t_end], may be outside the umbra
  // (conservative: the umbra of radius R - z alpha at depth z behind the terminator plane,
  // narrowed by the deepest z of the segment). The umbra is convex along a line, so checking
  // the segment's end suffices when its start is in the umbra.
  bool segmentLeavesUmbra(const Vec3& x, const Vec3& d, double t_end, const Vec3& sun) const;
  // Distance along x + t d at which the line leaves the shadow of the disc's centre (the
  // cylinder of radius R behind the terminator plane), for x inside it; t_max if not before.
  double shadowExit(const Vec3& x, const Vec3& d, const Vec3& sun, double t_max) const;

  // Guided directions from an umbra vertex at radius r, up n, sun s: the band of directions
  // towards the sun's azimuth (|phi| <= kGuideAzimuth) whose elevation lies between just below
  // the horizon's dip and kGuideElevation above it, uniform in solid angle. These are the
  // directions that graze the planet towards the lit part of the atmosphere, a few 1e-3 of the
  // sphere that phase sampling alone rarely picks. `ground`: the vertex is on the ground (no
  // direction below the local horizontal).
  Vec3 sampleGuide(const Vec3& n, double r, const Vec3& sun, bool ground, double u1, double u2) const;
  double guidePdf(const Vec3& n, double r, const Vec3& sun, bool ground, const Vec3& d) const;

  static constexpr int kIntervals = 48;
  static constexpr double kGuideShare = 0.5;  // probability of a guided direction at umbra vertices

 private:
  double guideFloor(double r, bool ground) const;
  double rb_, rt_, alpha_;
  std::vector<std::vector<double>> sigma_t_;
  std::unique_ptr<ColumnTable> columns_;
};

// The tabulated collision pdf along one segment; edges t[0] = 0 .. t[K] = t_end. Interval i is
// chosen with probability cdf[i + 1] - cdf[i], and a distance in it with the density
// ~ exp(-kappa[i] (t - t[i])) (uniform where kappa is 0).
struct ForcedSegment {
  std::vector<double> t, cdf, kappa;
  double transmittance_end = 1;  // midpoint-rule estimate over the whole segment
  // Samples an interval and a distance in it; returns the distance and writes its pdf.
  double sample(double u_interval, double u_offset, double& pdf) const;
};

}  // namespace sky::ref
