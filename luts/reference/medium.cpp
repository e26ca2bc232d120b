#include "medium.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sky::ref {

double densityAtAltitude(const DensityProfile& p, double h) {
  switch (p.kind) {
    case DensityProfile::Kind::Constant:
      return 1.0;
    case DensityProfile::Kind::Exponential:
      return std::exp(-h / p.scale_height_m);
    case DensityProfile::Kind::Layers: {
      const auto& a = p.layer_altitude_m;
      const auto& d = p.layer_density;
      if (a.empty() || h < a.front() || h > a.back()) return 0.0;
      const auto it = std::upper_bound(a.begin(), a.end(), h);
      if (it == a.end()) return d.back();
      const size_t i = static_cast<size_t>(it - a.begin()) - 1;
      const double u = (h - a[i]) / (a[i + 1] - a[i]);
      return d[i] + u * (d[i + 1] - d[i]);
    }
    case DensityProfile::Kind::Grid:
      break;
  }
  throw std::invalid_argument("density.type grid has no altitude-only value (it needs a point)");
}

double gridTexelCoordinate(double x, double lo, double hi, int n) {
  return std::clamp((x - lo) / (hi - lo) * n - 0.5, 0.0, static_cast<double>(n - 1));
}

void trilinearTexelRange(double x_lo, double x_hi, double lo, double hi, int n, int& i0, int& i1) {
  i0 = std::max(0, static_cast<int>(std::floor(gridTexelCoordinate(x_lo, lo, hi, n) - 1e-9)));
  i1 = std::min(n - 1, static_cast<int>(std::floor(gridTexelCoordinate(x_hi, lo, hi, n) + 1e-9)) + 1);
}

void gridValueRange(const DensityGrid& g, int i0, int i1, int j0, int j1, int k0, int k1, double& v_min,
                    double& v_max) {
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double v = g.values[static_cast<size_t>((k * g.ny + j) * g.nx + i)];
        v_max = std::max(v_max, v);
        v_min = std::min(v_min, v);
      }
}

double densityInGrid(const DensityGrid& g, const Vec3& x) {
  if (x.x < g.lo.x || x.y < g.lo.y || x.z < g.lo.z || x.x > g.hi.x || x.y > g.hi.y || x.z > g.hi.z)
    return 0.0;
  auto coord = [](double v, double lo, double hi, int n, int& i0, double& u) {
    const double c = gridTexelCoordinate(v, lo, hi, n);
    i0 = std::min(static_cast<int>(c), std::max(n - 2, 0));
    u = n > 1 ? c - i0 : 0.0;
  };
  int i, j, k;
  double u, v, w;
  coord(x.x, g.lo.x, g.hi.x, g.nx, i, u);
  coord(x.y, g.lo.y, g.hi.y, g.ny, j, v);
  coord(x.z, g.lo.z, g.hi.z, g.nz, k, w);
  auto at = [&](int ii, int jj, int kk) {
    ii = std::min(ii, g.nx - 1);
    jj = std::min(jj, g.ny - 1);
    kk = std::min(kk, g.nz - 1);
    return g.values[static_cast<size_t>((kk * g.ny + jj) * g.nx + ii)];
  };
  double s = 0;
  for (int dk = 0; dk < 2; ++dk)
    for (int dj = 0; dj < 2; ++dj)
      for (int di = 0; di < 2; ++di)
        s += (di ? u : 1 - u) * (dj ? v : 1 - v) * (dk ? w : 1 - w) * at(i + di, j + dj, k + dk);
  return s;
}

double componentDensity(const Atmosphere& atm, size_t c, const Vec3& x) {
  const double r = std::sqrt(x.x * x.x + x.y * x.y + x.z * x.z);
  if (r < atm.bottom_radius_m || r > atm.top_radius_m) return 0.0;
  const DensityProfile& p = atm.components[c].density;
  if (p.kind == DensityProfile::Kind::Grid) return p.grid ? densityInGrid(*p.grid, x) : 0.0;
  return densityAtAltitude(p, r - atm.bottom_radius_m);
}

std::vector<double> componentDensities(const Atmosphere& atm, const Vec3& x) {
  std::vector<double> out(atm.components.size());
  for (size_t c = 0; c < out.size(); ++c) out[c] = componentDensity(atm, c, x);
  return out;
}

void componentDensitiesAtRadius(const Atmosphere& atm, double r, double* out) {
  const bool inside = r >= atm.bottom_radius_m && r <= atm.top_radius_m;
  for (size_t c = 0; c < atm.components.size(); ++c)
    out[c] = inside ? densityAtAltitude(atm.components[c].density, r - atm.bottom_radius_m) : 0.0;
}

namespace {
template <class F>
Spectrum sumOver(const Atmosphere& atm, const Vec3& x, F coefficient) {
  Spectrum s(atm.wavelengths_nm.size(), 0.0);
  for (size_t c = 0; c < atm.components.size(); ++c) {
    const double rho = componentDensity(atm, c, x);
    if (rho == 0) continue;
    for (size_t l = 0; l < s.size(); ++l) s[l] += rho * coefficient(atm.components[c], l);
  }
  return s;
}
Spectrum scaled(const Spectrum& s, double rho) {
  Spectrum out(s);
  for (double& v : out) v *= rho;
  return out;
}
}  // namespace

Spectrum sigmaS(const Atmosphere& atm, const Vec3& x) {
  return sumOver(atm, x, [](const Component& c, size_t l) { return c.sigma_s[l]; });
}
Spectrum sigmaA(const Atmosphere& atm, const Vec3& x) {
  return sumOver(atm, x, [](const Component& c, size_t l) { return c.sigma_a[l]; });
}
Spectrum sigmaT(const Atmosphere& atm, const Vec3& x) {
  return sumOver(atm, x, [](const Component& c, size_t l) { return c.sigma_a[l] + c.sigma_s[l]; });
}
Spectrum componentSigmaS(const Atmosphere& atm, size_t c, const Vec3& x) {
  return scaled(atm.components[c].sigma_s, componentDensity(atm, c, x));
}
Spectrum componentSigmaA(const Atmosphere& atm, size_t c, const Vec3& x) {
  return scaled(atm.components[c].sigma_a, componentDensity(atm, c, x));
}
Spectrum componentSigmaT(const Atmosphere& atm, size_t c, const Vec3& x) {
  return scaled(componentExtinction(atm.components[c]), componentDensity(atm, c, x));
}

Spectrum componentExtinction(const Component& c) {
  Spectrum e(c.sigma_a.size());
  for (size_t l = 0; l < e.size(); ++l) e[l] = c.sigma_a[l] + c.sigma_s[l];
  return e;
}

Spectrum opticalDepthFromColumns(const Atmosphere& atm, const std::vector<double>& columns) {
  Spectrum tau(atm.wavelengths_nm.size(), 0.0);
  for (size_t c = 0; c < atm.components.size(); ++c)
    for (size_t l = 0; l < tau.size(); ++l)
      tau[l] += (atm.components[c].sigma_a[l] + atm.components[c].sigma_s[l]) * columns[c];
  return tau;
}

bool isSphericallySymmetric(const Atmosphere& atm) {
  return std::none_of(atm.components.begin(), atm.components.end(), [](const Component& c) {
    return c.density.kind == DensityProfile::Kind::Grid;
  });
}

}  // namespace sky::ref
