#include "atmosphere_tables.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "medium.h"
#include "parallel.h"
#include "sun_disc.h"
#include "transmittance.h"

namespace sky::ref {

namespace {
void split(double f, size_t n, size_t& i0, double& u) {
  const double c = std::clamp(f, 0.0, static_cast<double>(n - 1));
  i0 = std::min(static_cast<size_t>(c), n - 2);
  u = c - static_cast<double>(i0);
}
GridResolution tableResolution(int n_r, int n_x) {
  GridResolution g;
  g.n_r = n_r;
  g.n_mu_half = n_x;
  return g;
}
}  // namespace

ColumnTable::ColumnTable(const Atmosphere& atm, int n_r, int n_x, int threads)
    : nc_(atm.components.size()), nr_(static_cast<size_t>(n_r)), nx_(static_cast<size_t>(n_x)),
      map_(atm.bottom_radius_m, atm.top_radius_m, tableResolution(n_r, n_x)),
      H_(std::sqrt(atm.top_radius_m * atm.top_radius_m - atm.bottom_radius_m * atm.bottom_radius_m)),
      values_(nr_ * nx_ * nc_, 0.0) {
  ColumnOptions opt;
  opt.rel_tol = 1e-9;
  parallelFor(nr_ * nx_, threads, [&](size_t idx) {
    const size_t i = idx / nx_, k = idx % nx_;
    const double r = map_.radius(i);
    const double x = static_cast<double>(k) / static_cast<double>(nx_ - 1);
    const double mu = map_.muOfX(r, x, false);
    const auto col = columnDensityAlongRay(atm, r, mu, distanceToTop(r, mu, atm.top_radius_m), opt);
    for (size_t c = 0; c < nc_; ++c) values_[idx * nc_ + c] = col[c];
  });
}

void ColumnTable::toTop(double r, double mu, double* out) const {
  const double rb = map_.bottom();
  const double rho = std::sqrt(std::max((r - rb) * (r + rb), 0.0));
  size_t i0, k0;
  double ur, ux;
  split(rho / H_ * static_cast<double>(nr_ - 1), nr_, i0, ur);
  split(map_.xOf(r, std::max(mu, map_.horizonMu(r)), false) * static_cast<double>(nx_ - 1), nx_, k0, ux);
  const double* a = &values_[(i0 * nx_ + k0) * nc_];
  const double* b = &values_[(i0 * nx_ + k0 + 1) * nc_];
  const double* c = &values_[((i0 + 1) * nx_ + k0) * nc_];
  const double* d = &values_[((i0 + 1) * nx_ + k0 + 1) * nc_];
  for (size_t m = 0; m < nc_; ++m)
    out[m] = (1 - ur) * ((1 - ux) * a[m] + ux * b[m]) + ur * ((1 - ux) * c[m] + ux * d[m]);
}

SunTable::SunTable(const Atmosphere& atm, const ColumnTable& columns, int n_r, int n_u, int threads)
    : nl_(atm.wavelengths_nm.size()), nr_(static_cast<size_t>(n_r)), nu_(static_cast<size_t>(n_u)),
      rb_(atm.bottom_radius_m), rt_(atm.top_radius_m),
      H_(std::sqrt(rt_ * rt_ - rb_ * rb_)), y_min_(-1.2 * atm.sun_angular_radius_rad),
      t_(nr_ * nu_ * nl_, 0.0), tmu_(nr_ * nu_ * nl_, 0.0) {
  const size_t nc = atm.components.size();
  std::vector<Spectrum> ext;
  for (const Component& c : atm.components) ext.push_back(componentExtinction(c));
  parallelFor(nr_ * nu_, threads, [&](size_t idx) {
    const size_t i = idx / nu_, k = idx % nu_;
    const double rho = H_ * static_cast<double>(i) / static_cast<double>(nr_ - 1);
    const double r = i + 1 == nr_ ? rt_ : std::sqrt(rb_ * rb_ + rho * rho);
    const double mu_h = horizonMu(r, rb_);
    const double u = static_cast<double>(k) / static_cast<double>(nu_ - 1);
    const double mu_s = std::min(mu_h + y_min_ + (1 - mu_h - y_min_) * u * u, 1.0);
    std::vector<double> col(nc), v(2 * nl_);
    averageOverSunDisc(mu_s, atm.sun_angular_radius_rad, mu_h, 2 * nl_,
                       [&](double mu, double* out) {
                         columns.toTop(r, mu, col.data());
                         for (size_t l = 0; l < nl_; ++l) {
                           double tau = 0;
                           for (size_t c = 0; c < nc; ++c) tau += ext[c][l] * col[c];
                           out[l] = std::exp(-tau);
                           out[nl_ + l] = out[l] * std::max(mu, 0.0);
                         }
                       },
                       v.data());
    for (size_t l = 0; l < nl_; ++l) {
      t_[idx * nl_ + l] = v[l];
      tmu_[idx * nl_ + l] = v[nl_ + l];
    }
  });
}

void SunTable::lookup(double r, double mu_s, double* out_t, double* out_tmu) const {
  r = std::clamp(r, rb_, rt_);
  const double rho = std::sqrt(std::max((r - rb_) * (r + rb_), 0.0));
  size_t i0;
  double ur;
  split(rho / H_ * static_cast<double>(nr_ - 1), nr_, i0, ur);
  // Each level is looked up at its own mu_h so the shadow edge stays aligned between levels.
  for (size_t l = 0; l < nl_; ++l) out_t[l] = out_tmu[l] = 0;
  for (size_t a = 0; a < 2; ++a) {
    const size_t i = i0 + a;
    const double w = a ? ur : 1 - ur;
    const double rho_i = H_ * static_cast<double>(i) / static_cast<double>(nr_ - 1);
    const double ri = i + 1 == nr_ ? rt_ : std::sqrt(rb_ * rb_ + rho_i * rho_i);
    // Same offset from the horizon at level i as at r.
    const double y = mu_s - horizonMu(r, rb_);
    const double mu_h_i = horizonMu(ri, rb_);
    const double span = 1 - mu_h_i - y_min_;
    const double uu = std::sqrt(std::clamp((y - y_min_) / span, 0.0, 1.0));
    size_t k0;
    double uk;
    split(uu * static_cast<double>(nu_ - 1), nu_, k0, uk);
    for (size_t l = 0; l < nl_; ++l) {
      const size_t p = (i * nu_ + k0) * nl_ + l, q = (i * nu_ + k0 + 1) * nl_ + l;
      out_t[l] += w * ((1 - uk) * t_[p] + uk * t_[q]);
      out_tmu[l] += w * ((1 - uk) * tmu_[p] + uk * tmu_[q]);
    }
  }
}

}  // namespace sky::ref
