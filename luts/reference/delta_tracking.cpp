#include "delta_tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "grid_dda.h"
#include "medium.h"

namespace sky::ref {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack of the majorant check: envelope and density are evaluated by different
// formulas (r(t) vs the profile), which agree to ~1e-12.
constexpr double kSlack = 1e-9;
constexpr int kGridCell = 8;  // texels per majorant-grid cell along each axis
}  // namespace

// Coarse min/max grid over a DensityGrid. Cell (I,J,K) covers texels [I B, (I+1) B) of each
// axis; trilinear lookup (clamped at the box faces) anywhere in it mixes only samples with
// indices in [I B - 1, (I+1) B] (clamped to the grid), so their min and max bound rho there.
struct MajorantGrid {
  int cx = 0, cy = 0, cz = 0;
  Vec3 lo, hi, cell;  // box and cell size (metres)
  std::vector<double> max, min;
  explicit MajorantGrid(const DensityGrid& g) {
    if (g.nx < 1 || g.ny < 1 || g.nz < 1 ||
        g.values.size() != static_cast<size_t>(g.nx) * g.ny * g.nz)
      throw std::invalid_argument("density grid: values must hold nx * ny * nz samples");
    cx = (g.nx + kGridCell - 1) / kGridCell;
    cy = (g.ny + kGridCell - 1) / kGridCell;
    cz = (g.nz + kGridCell - 1) / kGridCell;
    lo = g.lo;
    hi = g.hi;
    cell = {(g.hi.x - g.lo.x) * kGridCell / g.nx, (g.hi.y - g.lo.y) * kGridCell / g.ny,
            (g.hi.z - g.lo.z) * kGridCell / g.nz};
    max.assign(static_cast<size_t>(cx) * cy * cz, 0.0);
    min.assign(max.size(), 0.0);
    for (int K = 0; K < cz; ++K)
      for (int J = 0; J < cy; ++J)
        for (int I = 0; I < cx; ++I) {
          double mx = -kInf, mn = kInf;
          gridValueRange(g, std::max(0, I * kGridCell - 1), std::min(g.nx - 1, (I + 1) * kGridCell),
                         std::max(0, J * kGridCell - 1), std::min(g.ny - 1, (J + 1) * kGridCell),
                         std::max(0, K * kGridCell - 1), std::min(g.nz - 1, (K + 1) * kGridCell), mn, mx);
          const size_t idx = static_cast<size_t>((K * cy + J) * cx + I);
          max[idx] = mx;
          min[idx] = mn;
        }
  }
};

TrackRay::TrackRay(const Vec3& origin, const Vec3& dir) : o(origin), d(dir) {
  t_star = -(o.x * d.x + o.y * d.y + o.z * d.z);
  // |o x d|^2: the squared closest-approach distance without the cancellation of r^2 - (o.d)^2.
  const double cx = o.y * d.z - o.z * d.y, cy = o.z * d.x - o.x * d.z, cz = o.x * d.y - o.y * d.x;
  p2 = cx * cx + cy * cy + cz * cz;
}

double TrackRay::radius(double t) const {
  const double s = t - t_star;
  return std::sqrt(p2 + s * s);
}

TrackedComponent makeTrackedComponent(const DensityProfile& profile, double bottom_radius,
                                      double top_radius, double majorant_scale) {
  TrackedComponent c;
  c.profile = &profile;
  c.bottom_radius = bottom_radius;
  c.top_radius = top_radius;
  c.majorant_scale = majorant_scale;
  if (profile.kind == DensityProfile::Kind::Grid) {
    if (!profile.grid) throw std::invalid_argument("density.type grid without grid data");
    c.grid = std::make_shared<MajorantGrid>(*profile.grid);
  }
  return c;
}

double trackedDensity(const TrackedComponent& c, const TrackRay& ray, double t) {
  const double r = ray.radius(t);
  if (r > c.top_radius || r < c.bottom_radius * (1 - 1e-12)) return 0.0;
  if (c.profile->kind == DensityProfile::Kind::Grid) return densityInGrid(*c.profile->grid, ray.at(t));
  return densityAtAltitude(*c.profile, r - c.bottom_radius);
}

namespace {

// Breakpoints of [ta, tb]: the ends, the closest approach t*, and the crossings of the spheres
// of the given radii (t = t* +- sqrt(R^2 - p^2)), sorted.
void splitAtRadii(const TrackRay& ray, double ta, double tb, const std::vector<double>& radii,
                  std::vector<double>& cuts) {
  cuts.clear();
  cuts.push_back(ta);
  cuts.push_back(tb);
  if (ray.t_star > ta && ray.t_star < tb) cuts.push_back(ray.t_star);
  const double p = std::sqrt(ray.p2);
  for (double R : radii) {
    if (R <= p) continue;
    const double s = std::sqrt((R - p) * (R + p));
    for (double t : {ray.t_star - s, ray.t_star + s})
      if (t > ta && t < tb) cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
}

void exponentialPieces(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                       std::vector<MajorantPiece>& out) {
  const double H = c.profile->scale_height_m;
  const double Rb = c.bottom_radius;
  // Chunk length sqrt(r H / 2): the tangent line and the chord of r(t) then differ by at most
  // L^2 / (2 r) = H / 4 in altitude, so rho_hi / rho_lo <= e^{1/4}.
  const double max_len = std::sqrt(0.5 * Rb * H);
  std::vector<double> bounds{ta};
  if (ray.t_star > ta && ray.t_star < tb) bounds.push_back(ray.t_star);
  bounds.push_back(tb);
  for (size_t s = 0; s + 1 < bounds.size(); ++s) {
    const double a0 = bounds[s], b0 = bounds[s + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b0 - a0) / max_len)));
    for (int i = 0; i < n; ++i) {
      const double a = a0 + (b0 - a0) * i / n, b = (i + 1 == n) ? b0 : a0 + (b0 - a0) * (i + 1) / n;
      if (!(b > a)) continue;
      // The lowest point of the piece: the end nearer to t*, since r is monotone on each side.
      const double ts = (b <= ray.t_star) ? b : a;
      const double rs = ray.radius(ts);
      const double slope = (ts - ray.t_star) / rs;  // dr/dt at ts
      const double hs = rs - Rb;
      MajorantPiece p;
      p.t0 = a;
      p.t1 = b;
      p.hi0 = std::exp(-(hs + slope * (a - ts)) / H);
      p.c_hi = slope / H;
      const double ha = ray.radius(a) - Rb, hb = ray.radius(b) - Rb;
      p.lo0 = std::exp(-ha / H);
      p.c_lo = (hb - ha) / ((b - a) * H);
      out.push_back(p);
    }
  }
}

void layerPieces(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                 std::vector<MajorantPiece>& out) {
  const auto& alt = c.profile->layer_altitude_m;
  if (alt.empty()) return;
  std::vector<double> radii;
  for (size_t i = 0; i < alt.size(); ++i) {
    radii.push_back(c.bottom_radius + alt[i]);
    if (i + 1 < alt.size())
      for (int k = 1; k < 4; ++k) radii.push_back(c.bottom_radius + alt[i] + (alt[i + 1] - alt[i]) * k / 4);
  }
  std::vector<double> cuts;
  splitAtRadii(ray, ta, tb, radii, cuts);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (!(b > a)) continue;
    // rho is linear in h between breakpoints and h monotone on the piece: the ends bound it.
    // The midpoint decides which layer the piece lies in, robust to rounding at the ends.
    const double hm = ray.radius(0.5 * (a + b)) - c.bottom_radius;
    if (hm < alt.front() || hm > alt.back()) continue;  // zero density outside the layers
    const double ra = densityAtAltitude(*c.profile, ray.radius(a) - c.bottom_radius);
    const double rb = densityAtAltitude(*c.profile, ray.radius(b) - c.bottom_radius);
    MajorantPiece p;
    p.t0 = a;
    p.t1 = b;
    p.hi0 = std::max(ra, rb);
    p.lo0 = std::min(ra, rb);
    if (p.hi0 <= 0) continue;
    out.push_back(p);
  }
}

void gridPieces(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                std::vector<MajorantPiece>& out) {
  const MajorantGrid& g = *c.grid;
  double t0 = ta, t1 = tb;
  if (!clipToBox(g.lo, g.hi, ray.o, ray.d, t0, t1)) return;
  // The coarse cells from the entry point, the first one found a relative 1e-9 of the span past it.
  const double h[3] = {g.cell.x, g.cell.y, g.cell.z};
  const int n[3] = {g.cx, g.cy, g.cz};
  GridDda dda(g.lo, h, n, ray.o, ray.d, t0, t1, t0 + 1e-9 * (t1 - t0));
  GridCellSegment s;
  while (dda.next(s)) {
    const size_t idx = static_cast<size_t>((s.cell[2] * g.cy + s.cell[1]) * g.cx + s.cell[0]);
    if (g.max[idx] > 0)
      out.push_back(MajorantPiece::constant(s.t0, s.t1, g.max[idx], g.min[idx], g.max[idx] == g.min[idx]));
  }
}

}  // namespace

void majorantPieces(const TrackedComponent& c, const TrackRay& ray, double ta, double tb,
                    std::vector<MajorantPiece>& out) {
  out.clear();
  if (!(tb > ta)) return;
  switch (c.profile->kind) {
    case DensityProfile::Kind::Constant:
      out.push_back(MajorantPiece::constant(ta, tb, 1, 1, true));
      break;
    case DensityProfile::Kind::Exponential:
      exponentialPieces(c, ray, ta, tb, out);
      break;
    case DensityProfile::Kind::Layers:
      layerPieces(c, ray, ta, tb, out);
      break;
    case DensityProfile::Kind::Grid:
      gridPieces(c, ray, ta, tb, out);
      break;
  }
  if (c.majorant_scale != 1)
    for (MajorantPiece& p : out) {
      p.hi0 *= c.majorant_scale;
      p.exact = false;
    }
}

double sampleFreeFlight(const TrackedComponent& c, double sigma, const TrackRay& ray, double ta,
                        double t_cap, Rng& rng, TrackingStats& stats,
                        std::vector<MajorantPiece>& pieces) {
  if (!(sigma > 0) || !(t_cap > ta)) return kInf;
  majorantPieces(c, ray, ta, t_cap, pieces);
  for (const MajorantPiece& p : pieces) {
    // Delta tracking against sigma rho_hi: a tentative collision is real with probability
    // rho / rho_hi; none left on this piece: the next one restarts the (memoryless) process.
    const double t = majorantProcess(
        p.t0, p.t1, p.c_hi, [&](double u) { return sigma * p.hi(u); }, rng, [&](double u) {
          if (p.exact) return true;  // the majorant is the density: every event is real
          const double rho = trackedDensity(c, ray, u);
          const double hi = p.hi(u);
          ++stats.tentative;
          if (rho > hi * (1 + kSlack) + 1e-300) ++stats.violations;
          return rng.uniform() * hi < rho;
        });
    if (t < kInf) return t;
  }
  return kInf;
}

double estimateTransmittance(const TrackedComponent& c, double sigma, const TrackRay& ray,
                             double ta, double tb, Rng& rng, TrackingStats& stats,
                             std::vector<MajorantPiece>& pieces) {
  if (!(sigma > 0) || !(tb > ta)) return 1.0;
  majorantPieces(c, ray, ta, tb, pieces);
  double T = 1;
  for (const MajorantPiece& p : pieces) {
    // Control part, exactly: exp(-sigma integral rho_lo).
    T *= std::exp(-sigma * envelopeIntegral(p.lo0, p.c_lo, p.t1 - p.t0));
    if (p.exact) continue;
    // Residual part by ratio tracking against sigma rho_hi >= sigma (rho - rho_lo).
    majorantProcess(
        p.t0, p.t1, p.c_hi, [&](double u) { return sigma * p.hi(u); }, rng, [&](double u) {
          const double rho = trackedDensity(c, ray, u);
          const double hi = p.hi(u);
          const double lo = p.lo(u);
          ++stats.tentative;
          if (rho > hi * (1 + kSlack) + 1e-300 || rho < lo * (1 - kSlack) - 1e-300) ++stats.violations;
          T *= 1 - (rho - lo) / hi;
          return false;
        });
    // Roulette a vanishing estimate (unbiased: survivors are scaled up by 1/q).
    if (T < 1e-3) {
      if (rng.uniform() * 1e-3 >= T) return 0.0;
      T = 1e-3;
    }
  }
  return T;
}

}  // namespace sky::ref
