#pragma once
// Free-flight sampling and transmittance estimation along a ray through one density component,
// against conservative majorants (pbrt-v4 vocabulary: sigma_maj, T_maj).
//
// The ray is cut into pieces; on each piece the component's density rho is bracketed by two
// analytic envelopes, rho_lo(t) <= rho(t) <= rho_hi(t), each of the form a exp(-c (t - t0)):
//  - Exponential profiles rho = exp(-h/H) in a spherical shell: r(t) = sqrt(p^2 + (t - t*)^2) is
//    convex in t, so its tangent at the piece's lowest point lies below it (h >= h_s + r'(t_s)
//    (t - t_s): an upper envelope exp(-(...)/H)) and its chord lies above it (a lower envelope).
//    Pieces are at most sqrt(r H / 2) long, so the two differ by at most e^{1/4}.
//  - Layers (piecewise linear in altitude): pieces end where the ray crosses the breakpoint
//    altitudes (each linear layer is subdivided in 4) and at the tangent point, so rho is
//    monotone on a piece and its end values bound it (constant envelopes).
//  - Constant: rho = 1 exactly (hi = lo): free flights invert the optical depth analytically and
//    the transmittance is exact.
//  - Grid: a coarse max/min grid (8^3 texels per cell) walked by a 3D DDA (grid_dda.h); constant
//    envelopes.
// Free flights use delta (Woodcock) tracking against sigma rho_hi. Transmittance uses residual
// ratio tracking (Novak et al. 2014) with rho_lo as the control: T = exp(-sigma integral rho_lo)
// * prod_i (1 - (rho(t_i) - rho_lo(t_i)) / rho_hi(t_i)) over the events of the majorant process,
// unbiased, and of low variance because the factors stay near 1.
// Every tentative event checks rho_lo <= rho <= rho_hi and counts violations (a too-small
// majorant biases delta tracking silently, DESIGN.md section 9); callers fail on any.
#include <memory>
#include <vector>

#include "atmosphere.h"
#include "envelope_segment.h"
#include "rng.h"

namespace sky::ref {

// A straight ray o + t d (|d| = 1) in the planet-centred frame, with the closest-approach form
// of its radius: r(t) = sqrt(p2 + (t - t_star)^2), p2 = |o x d|^2, t_star = -o.d.
struct TrackRay {
  Vec3 o, d;
  double t_star = 0, p2 = 0;
  TrackRay() = default;
  TrackRay(const Vec3& origin, const Vec3& dir);
  double radius(double t) const;
  Vec3 at(double t) const { return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z}; }
};

// A piece with its envelopes of rho: rho_lo(t) = lo0 exp(-c_lo (t - t0)) <= rho(t) <= rho_hi(t)
// = hi0 exp(-c_hi (t - t0)); exact where rho == rho_hi == rho_lo (constant density).
using MajorantPiece = EnvelopeSegment;

struct MajorantGrid;  // coarse grid of a DensityGrid (delta_tracking.cpp)

// One density component as the trackers see it.
struct TrackedComponent {
  const DensityProfile* profile = nullptr;
  double bottom_radius = 0, top_radius = 0;
  std::shared_ptr<const MajorantGrid> grid;  // Grid profiles only
  double majorant_scale = 1;  // test hook: < 1 makes the majorant wrong on purpose
};
TrackedComponent makeTrackedComponent(const DensityProfile& profile, double bottom_radius,
                                      double top_radius, double majorant_scale = 1);

struct TrackingStats {
  long tentative = 0;   // majorant events examined
  long violations = 0;  // rho > rho_hi or rho < rho_lo at an event
};

// The density of the component at parameter t along the ray.
double trackedDensity(const TrackedComponent& c, const TrackRay& ray, double t);
// The envelope pieces covering [ta, tb] (appended to `out`, which is cleared first).
void majorantPieces(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                    std::vector<MajorantPiece>& out);

// First real collision in (ta, t_cap) with extinction sigma * rho(t); +infinity if none.
double sampleFreeFlight(const TrackedComponent& c, double sigma, const TrackRay& ray, double ta,
                        double t_cap, Rng& rng, TrackingStats& stats,
                        std::vector<MajorantPiece>& scratch);
// Unbiased estimate of exp(-sigma integral_ta^tb rho dt).
double estimateTransmittance(const TrackedComponent& c, double sigma, const TrackRay& ray,
                             double ta, double tb, Rng& rng, TrackingStats& stats,
                             std::vector<MajorantPiece>& scratch);

}  // namespace sky::ref
