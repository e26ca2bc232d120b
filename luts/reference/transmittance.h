#pragma once
// Optical depth and transmittance between two points. Everything is computed through the column
// densities col_c = integral rho_c ds of the components (wavelength independent), then
// tau(lambda) = sum_c sigma_t,c(lambda) col_c and T = exp(-tau): one quadrature serves every
// wavelength. Columns come from adaptive Gauss-Kronrod quadrature (relative tolerance 1e-10 by
// default, breakpoints at the ray's lowest point and at the kinks of layer profiles and density
// grids), or from closed forms where they exist:
//   constant density:                 col = d                                  (homogeneous)
//   exponential, vertical ray h0->h1: col = H (exp(-h0/H) - exp(-h1/H))
//   layers (e.g. ozone tent), vertical ray: the exact integral of the piecewise-linear profile.
#include <vector>

#include "atmosphere.h"

namespace sky::ref {

struct ColumnOptions {
  double rel_tol = 1e-10;
  double abs_tol_m = 1e-9;    // absolute tolerance on a column (m of unit density)
  bool closed_forms = true;   // false: always use the quadrature (tests compare the two)
};

// Columns along the ray from radius r with direction cosine mu over a length d (spherically
// symmetric profiles; Grid components are ignored here, use columnDensityBetween).
std::vector<double> columnDensityAlongRay(const Atmosphere& atm, double r, double mu, double d,
                                          const ColumnOptions& opt = {});
// Columns along the segment a -> b (planet-centred frame), Grid components included.
std::vector<double> columnDensityBetween(const Atmosphere& atm, const Vec3& a, const Vec3& b,
                                         const ColumnOptions& opt = {});

// Transmittance exp(-tau) between two points, per wavelength.
Spectrum transmittanceBetween(const Atmosphere& atm, const Vec3& a, const Vec3& b);
// Transmittance from radius r along mu to the top of the atmosphere; 0 if the ray hits the ground.
Spectrum transmittanceToTop(const Atmosphere& atm, double r, double mu, const ColumnOptions& opt = {});
// Columns from r along mu to the top (for rays that do not hit the ground).
std::vector<double> columnToTop(const Atmosphere& atm, double r, double mu, const ColumnOptions& opt = {});

// Closed forms.
double exponentialColumnVertical(double scale_height_m, double h0, double h1);
double layersColumnVertical(const DensityProfile& p, double h0, double h1);
Spectrum homogeneousTransmittance(const Spectrum& sigma_t, double d);

}  // namespace sky::ref
