#pragma once
// Multiple scattering by successive orders of scattering (the radiosity-like method that
// Bruneton 2017's precomputation implements), double precision, multithreaded, deterministic.
//
// Orders: L = sum_n L_n. L_1 (single scattering + the sun reflected by the ground, + emission)
// is computed exactly per query (single_scattering.h). For n >= 2
//   L_n(x, w) = integral_0^d T(x, x_t) J_n(x_t, w) dt + T(x, x_g) (albedo/pi) E_{n-1}(x_g),
//   J_n(x, w) = sum_s sigma_s,s rho_s(x) I_s[L_{n-1}](x, w),  I_s[L] = integral p_s(w.w') L dw',
//   E_{n-1}(x_g) = integral_{mu>0} L_{n-1}(x_g, w') mu' dw'   (a ground bounce is one order).
// The grid (scattering_grid.h) holds I_s[L_n] at its nodes: L_n at the nodes comes from the
// transport integral along each node's ray (Gauss-Legendre between altitude levels; J_n there by
// lookup of I_s[L_{n-1}]: linear in (r, x, phi), geometric in mu_s where neighbours differ by
// > 10% (twilight); transmittance and sun from atmosphere_tables.h), then
// I_s[L_n] from the exact phase integral of its interpolant (phase_integral.h). Only I_s and
// the ground irradiance are stored: sum_{n=2}^{N} J_n = sum_s sigma_s rho_s I_s[sum_{n=1}^{N-1} L_n],
// so a query needs the accumulated I_s only. A query integrates that J (looked up at the query's
// own ray points, with sigma_s rho_s evaluated exactly there) along its exact ray, plus L_1 exact.
//
// Convergence: order n's contribution, measured over the grid as max over wavelengths of
// sum_nodes L_n / sum_nodes (L_1 + ... + L_n); iteration stops once it is below `convergence`
// (0.1%), and the order it sources, n+1, is still included (it costs nothing more). With
// max_orders = N the answer holds orders 1..N exactly (N = 1: no grid at all).
// Requires spherically symmetric density profiles (no Grid).
#include <memory>
#include <vector>

#include "atmosphere.h"
#include "scattering_grid.h"
#include "view_ray.h"

namespace sky::ref {

// Raised whenever the solver's answers change for the same options (a fix, not a resolution
// knob): the reference caches of the tests put it in their keys, so a build after the change
// recomputes instead of reading answers of the earlier solver.
constexpr int kOrdersSolverRevision = 2;

struct OrdersOptions {
  int max_orders = -1;        // -1: until converged; N >= 1: orders 1..N
  double convergence = 1e-3;  // stop when an order adds less than this fraction
  int order_cap = 60;         // never more orders than this (dense, conservative media)
  int threads = 0;            // 0: hardware concurrency
  bool progress = false;      // progress lines on stderr
  GridResolution grid;
  int table_r = 128, table_x = 256, table_sun_u = 512;
  double transport_level_fraction = 1.0;  // altitude levels every this many scale heights
  double transport_max_step_m = 10000;     // altitude levels at least this often
  double transport_max_segment_m = 100000;  // and no ray segment longer than this
  int transport_gauss = 2;
  RayNodeOptions query;       // a query's exact ray
};

struct OrdersReport {
  int orders = 1;                       // highest order in the answers
  std::vector<double> order_fraction;   // order n = 2.. : its share of L_1..L_n over the grid
  double residual_estimate = 0;         // estimated relative size of the omitted orders
  double precompute_seconds = 0;
};

struct SkyRadiance {
  Spectrum radiance;           // all included orders, W m^-2 sr^-1 nm^-1 (no direct sun)
  Spectrum single_scattering;  // order 1 alone
  Spectrum transmittance;      // view ray to the top; 0 if it hits the ground
};

struct SkyIrradiance {
  Spectrum direct;   // sun disc, on a horizontal plane, W m^-2 nm^-1
  Spectrum diffuse;  // sky radiance * cos over the upper hemisphere, all included orders
};

class ScatteringOrdersSolver {
 public:
  ScatteringOrdersSolver(const Atmosphere& atm, const OrdersOptions& opt);
  ~ScatteringOrdersSolver();
  ScatteringOrdersSolver(const ScatteringOrdersSolver&) = delete;
  ScatteringOrdersSolver& operator=(const ScatteringOrdersSolver&) = delete;

  SkyRadiance radiance(const ViewQuery& q) const;
  // Horizontal plane at the altitude; diffuse by a 16 x 24 (mu Gauss-Legendre x azimuth)
  // quadrature of radiance() over the upper hemisphere.
  SkyIrradiance irradiance(double altitude_m, double sun_zenith) const;
  const OrdersReport& report() const;
  const Atmosphere& atmosphere() const;

  // Test access: the phase integral's normalisation at a node (1 for exact quadrature).
  double phaseNormalisation(size_t phase, size_t r_level, size_t mu_node) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sky::ref
