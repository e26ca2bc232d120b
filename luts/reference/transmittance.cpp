#include "transmittance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "adaptive_quadrature.h"
#include "geometry.h"
#include "medium.h"

namespace sky::ref {

double exponentialColumnVertical(double H, double h0, double h1) {
  if (h1 < h0) std::swap(h0, h1);
  // integral_{h0}^{h1} exp(-h/H) dh = H (exp(-h0/H) - exp(-h1/H)); expm1 keeps it exact when
  // h1 - h0 << H: = H exp(-h0/H) (-expm1(-(h1-h0)/H)).
  return H * std::exp(-h0 / H) * -std::expm1(-(h1 - h0) / H);
}

double layersColumnVertical(const DensityProfile& p, double h0, double h1) {
  if (h1 < h0) std::swap(h0, h1);
  const auto& a = p.layer_altitude_m;
  const auto& d = p.layer_density;
  double sum = 0;
  // Exact integral of a piecewise-linear function: trapezoids on each clipped piece.
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    const double lo = std::max(h0, a[i]), hi = std::min(h1, a[i + 1]);
    if (hi <= lo) continue;
    auto rho = [&](double h) { return d[i] + (h - a[i]) / (a[i + 1] - a[i]) * (d[i + 1] - d[i]); };
    sum += 0.5 * (rho(lo) + rho(hi)) * (hi - lo);
  }
  return sum;
}

Spectrum homogeneousTransmittance(const Spectrum& sigma_t, double d) {
  Spectrum t(sigma_t.size());
  for (size_t l = 0; l < t.size(); ++l) t[l] = std::exp(-sigma_t[l] * d);
  return t;
}

namespace {

// Distances in (0, d) where the ray crosses the sphere of radius R.
void addCrossings(double r, double mu, double d, double R, std::vector<double>& breaks) {
  const SphereHit hit = intersectSphere(r, mu, R);
  if (!hit.hit) return;
  for (double t : {hit.t_near, hit.t_far})
    if (t > 0 && t < d) breaks.push_back(t);
}

}  // namespace

std::vector<double> columnDensityAlongRay(const Atmosphere& atm, double r, double mu, double d,
                                          const ColumnOptions& opt) {
  const size_t n = atm.components.size();
  std::vector<double> col(n, 0.0);
  if (!(d > 0)) return col;
  const double Rb = atm.bottom_radius_m;
  const bool vertical = std::abs(mu) == 1.0;
  std::vector<size_t> quad;  // components that need the quadrature
  for (size_t c = 0; c < n; ++c) {
    const DensityProfile& p = atm.components[c].density;
    if (p.kind == DensityProfile::Kind::Grid) continue;
    if (opt.closed_forms && p.kind == DensityProfile::Kind::Constant) {
      // Inside the shell the density is 1; the caller keeps segments inside the shell.
      col[c] = d;
    } else if (opt.closed_forms && vertical && p.kind == DensityProfile::Kind::Exponential) {
      const double h0 = r - Rb, h1 = r + mu * d - Rb;
      col[c] = exponentialColumnVertical(p.scale_height_m, h0, h1);
    } else if (opt.closed_forms && vertical && p.kind == DensityProfile::Kind::Layers) {
      col[c] = layersColumnVertical(p, r - Rb, r + mu * d - Rb);
    } else {
      quad.push_back(c);
    }
  }
  if (quad.empty()) return col;
  std::vector<double> breaks{0.0, d};
  const double t_low = -r * mu;  // lowest point of the line
  if (t_low > 0 && t_low < d) breaks.push_back(t_low);
  for (size_t c : quad) {
    const DensityProfile& p = atm.components[c].density;
    if (p.kind == DensityProfile::Kind::Layers)
      for (double h : p.layer_altitude_m) addCrossings(r, mu, d, Rb + h, breaks);
  }
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> rho(n);
  auto f = [&](double t, double* out) {
    componentDensitiesAtRadius(atm, radiusAt(r, mu, t), rho.data());
    for (size_t k = 0; k < quad.size(); ++k) out[k] = rho[quad[k]];
  };
  const QuadratureResult q = integrateAdaptive(f, quad.size(), breaks, opt.rel_tol, opt.abs_tol_m);
  for (size_t k = 0; k < quad.size(); ++k) col[quad[k]] = q.value[k];
  return col;
}

std::vector<double> columnDensityBetween(const Atmosphere& atm, const Vec3& a, const Vec3& b,
                                         const ColumnOptions& opt) {
  const Vec3 ab = vec::sub(b, a);
  const double d = vec::length(ab);
  const size_t n = atm.components.size();
  std::vector<double> col(n, 0.0);
  if (!(d > 0)) return col;
  const double r = vec::length(a);
  const double mu = r > 0 ? std::clamp(vec::dot(a, ab) / (r * d), -1.0, 1.0) : 1.0;
  // The shell part of the segment: clip [0, d] to bottom <= r(t) <= top. A segment may pass
  // through vacuum above the top or (for callers testing geometry) below the ground.
  std::vector<double> cuts{0.0, d};
  addCrossings(r, mu, d, atm.top_radius_m, cuts);
  addCrossings(r, mu, d, atm.bottom_radius_m, cuts);
  std::sort(cuts.begin(), cuts.end());
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double t0 = cuts[i], t1 = cuts[i + 1];
    const double rm = radiusAt(r, mu, 0.5 * (t0 + t1));
    if (rm < atm.bottom_radius_m || rm > atm.top_radius_m || t1 <= t0) continue;
    const double r0 = radiusAt(r, mu, t0);
    const double mu0 = muAt(r, mu, t0);
    const auto piece = columnDensityAlongRay(atm, r0, mu0, t1 - t0, opt);
    for (size_t c = 0; c < n; ++c) col[c] += piece[c];
    // Grid components: trilinear density is polynomial between the planes of texel centres, so
    // breakpoints at those planes make each GK15 piece exact up to round-off.
    for (size_t c = 0; c < n; ++c) {
      const DensityProfile& p = atm.components[c].density;
      if (p.kind != DensityProfile::Kind::Grid || !p.grid) continue;
      const DensityGrid& g = *p.grid;
      const Vec3 dir = vec::scale(1.0 / d, ab);
      std::vector<double> breaks{t0, t1};
      auto planes = [&](double o, double v, double lo, double hi, int cells) {
        if (v == 0) return;
        for (int k = -1; k <= cells; ++k) {
          const double x = k < 0 ? lo : k == cells ? hi : lo + (k + 0.5) * (hi - lo) / cells;
          const double t = (x - o) / v;
          if (t > t0 && t < t1) breaks.push_back(t);
        }
      };
      planes(a.x, dir.x, g.lo.x, g.hi.x, g.nx);
      planes(a.y, dir.y, g.lo.y, g.hi.y, g.ny);
      planes(a.z, dir.z, g.lo.z, g.hi.z, g.nz);
      std::sort(breaks.begin(), breaks.end());
      auto f = [&](double t, double* out) { out[0] = componentDensity(atm, c, vec::along(a, t, dir)); };
      col[c] += integrateAdaptive(f, 1, breaks, opt.rel_tol, opt.abs_tol_m).value[0];
    }
  }
  return col;
}

Spectrum transmittanceBetween(const Atmosphere& atm, const Vec3& a, const Vec3& b) {
  const Spectrum tau = opticalDepthFromColumns(atm, columnDensityBetween(atm, a, b));
  Spectrum t(tau.size());
  for (size_t l = 0; l < t.size(); ++l) t[l] = std::exp(-tau[l]);
  return t;
}

std::vector<double> columnToTop(const Atmosphere& atm, double r, double mu, const ColumnOptions& opt) {
  return columnDensityAlongRay(atm, r, mu, distanceToTop(r, mu, atm.top_radius_m), opt);
}

Spectrum transmittanceToTop(const Atmosphere& atm, double r, double mu, const ColumnOptions& opt) {
  if (rayHitsGround(r, mu, atm.bottom_radius_m)) return Spectrum(atm.wavelengths_nm.size(), 0.0);
  const Spectrum tau = opticalDepthFromColumns(atm, columnToTop(atm, r, mu, opt));
  Spectrum t(tau.size());
  for (size_t l = 0; l < t.size(); ++l) t[l] = std::exp(-tau[l]);
  return t;
}

}  // namespace sky::ref
