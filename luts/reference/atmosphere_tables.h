#pragma once
// Tabulated transmittance for the scattering-orders grid (never for a query's order 1, which is
// exact): column densities to the top of the atmosphere, and the sun's disc-averaged
// transmittance. Both are computed from the exact quadratures and interpolated bilinearly:
//  ColumnTable: col_c(r, mu) for rays that do not hit the ground, on (rho, x) with the sky-half
//    mapping of ScatteringGrid (dense at the horizon). The solver takes the column between the
//    origin of a ray and the point at distance t as a difference of two table values:
//    col(r, mu) - col(r_t, mu_t) for sky rays; for ground rays the reversed directions (which
//    reach the top), col(r_t, -mu_t) - col(r, -mu) (Bruneton 2017, GetTransmittance).
//  SunTable: <T(r, mu')> and <T(r, mu') max(mu', 0)> over the solar disc (sun_disc.h), on
//    (rho, u) with mu_s = mu_h(r) + y_min + (1 - mu_h(r) - y_min) u^2 (dense at the shadow edge).
#include <vector>

#include "atmosphere.h"
#include "scattering_grid.h"

namespace sky::ref {

class ColumnTable {
 public:
  ColumnTable(const Atmosphere& atm, int n_r, int n_x, int threads);
  // Columns from r along mu to the top (mu is clamped to the sky half).
  void toTop(double r, double mu, double* out) const;
  size_t components() const { return nc_; }

 private:
  size_t nc_, nr_, nx_;
  ScatteringGrid map_;
  double H_;
  std::vector<double> values_;  // [(i * nx + k) * nc + c]
};

class SunTable {
 public:
  SunTable(const Atmosphere& atm, const ColumnTable& columns, int n_r, int n_u, int threads);
  // Disc-averaged transmittance (out_t) and transmittance times cosine (out_tmu), per wavelength.
  void lookup(double r, double mu_s, double* out_t, double* out_tmu) const;

 private:
  size_t nl_, nr_, nu_;
  double rb_, rt_, H_, y_min_;
  std::vector<double> t_, tmu_;  // [(i * nu + k) * nl + l]
};

}  // namespace sky::ref
