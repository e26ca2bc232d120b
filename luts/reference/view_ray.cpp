#include "view_ray.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "gauss_legendre.h"
#include "geometry.h"
#include "transmittance.h"

namespace sky::ref {

ViewRay makeViewRay(const Atmosphere& atm, const ViewQuery& q) {
  const double pi = std::numbers::pi;
  if (!(q.altitude_m >= 0 && std::isfinite(q.altitude_m)))
    throw std::invalid_argument("--altitude must be >= 0 m, got " + std::to_string(q.altitude_m));
  if (!(q.sun_zenith >= 0 && q.sun_zenith <= pi))
    throw std::invalid_argument("--sun-zenith must be in [0, 180] deg");
  if (!(q.view_zenith >= 0 && q.view_zenith <= pi))
    throw std::invalid_argument("--view-zenith must be in [0, 180] deg");
  if (!std::isfinite(q.view_azimuth)) throw std::invalid_argument("--view-azimuth must be finite");
  ViewRay ray;
  const double r0 = atm.bottom_radius_m + q.altitude_m;
  const double mu0 = std::cos(q.view_zenith), mu_s0 = std::cos(q.sun_zenith);
  ray.nu = std::clamp(mu0 * mu_s0 + std::sin(q.view_zenith) * std::sin(q.sun_zenith) * std::cos(q.view_azimuth),
                      -1.0, 1.0);
  double t_entry = 0, r = 0, mu = 0;
  if (!enterAtmosphere(r0, mu0, atm.top_radius_m, t_entry, r, mu)) return ray;
  ray.in_atmosphere = true;
  ray.r = r;
  ray.mu = mu;
  ray.mu_s = std::clamp((r0 * mu_s0 + t_entry * ray.nu) / r, -1.0, 1.0);
  ray.hits_ground = rayHitsGround(r, mu, atm.bottom_radius_m);
  ray.length = ray.hits_ground ? distanceToGround(r, mu, atm.bottom_radius_m)
                               : distanceToTop(r, mu, atm.top_radius_m);
  return ray;
}

std::vector<double> altitudeLevels(const Atmosphere& atm, double fraction, double max_step_m) {
  const double top = atm.top_radius_m - atm.bottom_radius_m;
  std::vector<double> levels{0.0, top};
  for (double h = max_step_m; h < top; h += max_step_m) levels.push_back(h);
  for (const Component& c : atm.components) {
    const DensityProfile& p = c.density;
    if (p.kind == DensityProfile::Kind::Exponential) {
      // Dense near the ground where the profile matters; above 12 H its density is < 1e-5.
      const double step = fraction * p.scale_height_m;
      for (double h = step; h < std::min(top, 12 * p.scale_height_m); h += step) levels.push_back(h);
    } else if (p.kind == DensityProfile::Kind::Layers) {
      for (double h : p.layer_altitude_m)
        if (h > 0 && h < top) levels.push_back(h);
      for (size_t i = 0; i + 1 < p.layer_altitude_m.size(); ++i) {
        const double a = p.layer_altitude_m[i], b = p.layer_altitude_m[i + 1];
        const int pieces = static_cast<int>(std::ceil((b - a) / max_step_m));
        for (int k = 1; k < pieces; ++k) {
          const double h = a + (b - a) * k / pieces;
          if (h > 0 && h < top) levels.push_back(h);
        }
      }
    }
  }
  std::sort(levels.begin(), levels.end());
  // Merge levels closer than 1 m.
  std::vector<double> out;
  for (double h : levels)
    if (out.empty() || h - out.back() > 1.0) out.push_back(h);
  if (out.back() < top) out.back() = top;
  return out;
}

std::vector<double> rayBreakpoints(double r, double mu, double d, double Rb,
                                   const std::vector<double>& levels, double max_segment_m) {
  std::vector<double> b{0.0, d};
  const double t_low = -r * mu;
  if (t_low > 0 && t_low < d) b.push_back(t_low);
  for (double h : levels) {
    const SphereHit hit = intersectSphere(r, mu, Rb + h);
    if (!hit.hit) continue;
    for (double t : {hit.t_near, hit.t_far})
      if (t > 0 && t < d) b.push_back(t);
  }
  std::sort(b.begin(), b.end());
  std::vector<double> out{0.0};
  for (size_t i = 1; i < b.size(); ++i) {
    const double a = out.back(), e = b[i];
    if (e - a < 1e-6 * std::max(1.0, d)) continue;
    const int pieces = static_cast<int>(std::ceil((e - a) / max_segment_m));
    for (int k = 1; k <= pieces; ++k) out.push_back(a + (e - a) * k / pieces);
  }
  if (out.size() == 1) out.push_back(d);
  out.back() = d;
  return out;
}

namespace {

// Signed angle of the sun centre above the horizon seen from the point at t, minus `offset`.
double shadowFunction(const ViewRay& ray, double Rb, double t, double offset) {
  const double rt = radiusAt(ray.r, ray.mu, t);
  const double mus = std::clamp((ray.r * ray.mu_s + t * ray.nu) / rt, -1.0, 1.0);
  return std::acos(horizonMu(rt, Rb)) - std::acos(mus) - offset;
}

void addShadowBreaks(const Atmosphere& atm, const ViewRay& ray, std::vector<double>& b) {
  const double alpha = atm.sun_angular_radius_rad;
  const int n = 256;
  for (double offset : {-alpha, 0.0, alpha}) {
    double t_prev = 0, f_prev = shadowFunction(ray, atm.bottom_radius_m, 0, offset);
    for (int i = 1; i <= n; ++i) {
      const double t = ray.length * i / n;
      const double f = shadowFunction(ray, atm.bottom_radius_m, t, offset);
      if ((f < 0) != (f_prev < 0)) {
        double lo = t_prev, hi = t, flo = f_prev;
        for (int it = 0; it < 60 && hi - lo > 1e-3; ++it) {
          const double m = 0.5 * (lo + hi);
          const double fm = shadowFunction(ray, atm.bottom_radius_m, m, offset);
          if ((fm < 0) == (flo < 0)) {
            lo = m;
            flo = fm;
          } else {
            hi = m;
          }
        }
        b.push_back(0.5 * (lo + hi));
      }
      t_prev = t;
      f_prev = f;
    }
  }
}

}  // namespace

std::vector<RayNode> viewRayNodes(const Atmosphere& atm, const ViewRay& ray,
                                  const RayNodeOptions& opt, std::vector<double>& total) {
  const size_t nc = atm.components.size();
  total.assign(nc, 0.0);
  std::vector<RayNode> nodes;
  if (!ray.in_atmosphere || !(ray.length > 0)) return nodes;
  const auto levels = altitudeLevels(atm, opt.level_fraction, opt.max_level_step_m);
  std::vector<double> b = rayBreakpoints(ray.r, ray.mu, ray.length, atm.bottom_radius_m, levels,
                                         opt.max_segment_m);
  if (opt.shadow_breaks) {
    addShadowBreaks(atm, ray, b);
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end(), [](double x, double y) { return y - x < 1e-3; }), b.end());
    b.back() = ray.length;
  }
  const GaussLegendreRule rule = gaussLegendre(opt.gauss_points);
  std::vector<double> cumulative(nc, 0.0);
  for (size_t s = 0; s + 1 < b.size(); ++s) {
    const double a = b[s], e = b[s + 1];
    const double ra = radiusAt(ray.r, ray.mu, a), mua = muAt(ray.r, ray.mu, a);
    for (size_t i = 0; i < rule.x.size(); ++i) {
      RayNode n;
      n.t = 0.5 * (a + e) + 0.5 * (e - a) * rule.x[i];
      n.weight = 0.5 * (e - a) * rule.w[i];
      n.r = radiusAt(ray.r, ray.mu, n.t);
      n.mu = muAt(ray.r, ray.mu, n.t);
      n.mu_s = std::clamp((ray.r * ray.mu_s + n.t * ray.nu) / n.r, -1.0, 1.0);
      n.column = columnDensityAlongRay(atm, ra, mua, n.t - a);
      for (size_t c = 0; c < nc; ++c) n.column[c] += cumulative[c];
      nodes.push_back(std::move(n));
    }
    const auto seg = columnDensityAlongRay(atm, ra, mua, e - a);
    for (size_t c = 0; c < nc; ++c) cumulative[c] += seg[c];
  }
  total = cumulative;
  return nodes;
}

}  // namespace sky::ref
