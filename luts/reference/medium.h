#pragma once
// Evaluation of the medium at a point: density profiles rho(x) and the coefficient spectra
// sigma_s(x) = sum_i rho_i(x) sigma_s,i, sigma_a(x) likewise, sigma_t = sigma_a + sigma_s.
// Points are in the planet-centred frame (metres); altitude = |x| - bottom_radius. The medium is
// empty outside the shell bottom_radius <= |x| <= top_radius.
#include <vector>

#include "atmosphere.h"

namespace sky::ref {

// rho(altitude) of a spherically symmetric profile (Constant, Exponential, Layers); throws
// std::invalid_argument for a Grid (it needs a point).
double densityAtAltitude(const DensityProfile& p, double altitude_m);
// Trilinear lookup in a DensityGrid (texel centres, clamped inside the box, 0 outside it).
double densityInGrid(const DensityGrid& g, const Vec3& x);
// The continuous texel coordinate of x along one axis of n samples over [lo, hi] (sample i at
// the texel centre lo + (i + 0.5) (hi - lo) / n): s = (x - lo) / (hi - lo) n - 0.5, clamped to
// [0, n - 1] as the lookup clamps at the box faces; the lookup mixes samples floor(s) and
// floor(s) + 1 (clamped).
double gridTexelCoordinate(double x, double lo, double hi, int n);
// The samples [i0, i1] that a trilinear lookup anywhere in [x_lo, x_hi] mixes along one axis of
// n samples over [lo, hi]: [floor(s(x_lo)), floor(s(x_hi)) + 1], clamped to the grid, with 1e-9
// of a texel of slack (a coordinate on a texel centre may round to either side).
void trilinearTexelRange(double x_lo, double x_hi, double lo, double hi, int n, int& i0, int& i1);
// Widens [v_min, v_max] to hold every sample of g with indices in [i0, i1] x [j0, j1] x [k0, k1]:
// the bounds of a trilinear lookup over the region those samples cover.
void gridValueRange(const DensityGrid& g, int i0, int i1, int j0, int j1, int k0, int k1, double& v_min,
                    double& v_max);

// rho_c(x) for component c, 0 outside the atmosphere shell.
double componentDensity(const Atmosphere& atm, size_t c, const Vec3& x);
// All components' densities at x (one per component).
std::vector<double> componentDensities(const Atmosphere& atm, const Vec3& x);
// Same for spherically symmetric atmospheres, from the radius r = |x|.
void componentDensitiesAtRadius(const Atmosphere& atm, double r, double* out);

// Summed coefficient spectra at x (m^-1), one value per wavelength.
Spectrum sigmaS(const Atmosphere& atm, const Vec3& x);
Spectrum sigmaA(const Atmosphere& atm, const Vec3& x);
Spectrum sigmaT(const Atmosphere& atm, const Vec3& x);
// Per component: rho_c(x) sigma_s,c.
Spectrum componentSigmaS(const Atmosphere& atm, size_t c, const Vec3& x);
Spectrum componentSigmaA(const Atmosphere& atm, size_t c, const Vec3& x);
Spectrum componentSigmaT(const Atmosphere& atm, size_t c, const Vec3& x);
// Unit-density extinction sigma_a,c + sigma_s,c per wavelength.
Spectrum componentExtinction(const Component& c);
// Optical depth per wavelength from per-component column densities: tau = sum_c sigma_t,c col_c.
Spectrum opticalDepthFromColumns(const Atmosphere& atm, const std::vector<double>& columns);

// True when every density profile depends on altitude only (no Grid): required by the orders
// solver, whose grid assumes spherical symmetry.
bool isSphericallySymmetric(const Atmosphere& atm);

}  // namespace sky::ref
