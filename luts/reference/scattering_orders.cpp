#include "scattering_orders.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "atmosphere_tables.h"
#include "gauss_legendre.h"
#include "geometry.h"
#include "medium.h"
#include "parallel.h"
#include "phase_integral.h"
#include "single_scattering.h"

namespace sky::ref {

namespace {
constexpr size_t kMaxComponents = 16;
// Interpolation between the two mu_s neighbours. Into the twilight the scattered radiance falls
// by a factor ~3 per degree of sun elevation, exponentially, and linear interpolation across a
// 2 degree cell overestimates it by tens of percent (measured against the path tracer: +31% at
// order 2, sun 5 deg below the horizon). Where the neighbours differ by more than 10%, the
// interpolation is geometric (exact for an exponential); below that linear and geometric differ
// by < (ln 1.1)^2 / 8 = 0.11%, so the switch is seamless. The ground irradiance per mu_s node
// falls the same way and is interpolated the same way (linearly it made the ground seen from 0 m
// at sun 96 deg 9.3% too bright against the hemisphere integral of the solver's own sky).
inline double lerpSun(double a, double b, double u) {
  if (a > 0 && b > 0 && (a > 1.1 * b || b > 1.1 * a)) return a * std::pow(b / a, u);
  return a + u * (b - a);
}
// The phase quadrature's allowed error (the earth preset's g = 0.8 integrates to 1 within 1e-6).
constexpr double kPhaseQuadratureTolerance = 1e-3;
// Successive orders of a physical medium shrink (the earth's ratio is ~0.35, a conservative
// optically thick one approaches 1 from below); a solve whose orders grow past this diverges.
constexpr double kDivergentOrderRatio = 1.5;
double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

struct ScatteringOrdersSolver::Impl {
  Atmosphere atm;
  OrdersOptions opt;
  OrdersReport report;
  size_t nl = 0, nc = 0, ns = 0;
  std::vector<size_t> scat;                 // indices of scattering components
  std::vector<std::vector<double>> ext;     // [component][wavelength] sigma_t
  std::unique_ptr<ScatteringGrid> grid;
  std::unique_ptr<ColumnTable> columns;
  std::unique_ptr<SunTable> sun;
  std::unique_ptr<PhaseIntegral> phase;
  std::vector<double> levels;               // transport altitude levels
  GaussLegendreRule rule;
  std::vector<double> I_total;              // accumulated I_s[L_1 + ... + L_{N-1}] at the nodes
  std::vector<double> E_total;              // accumulated ground irradiance per mu_s node

  // Transport along the geometric ray of level i and direction node k, for every sun node j and
  // azimuth node l at once: positions, transmittance and densities along the ray do not depend
  // on (j, l), and neither does the (r, mu) part of the lookup, so I_src is first interpolated
  // in (r, x) onto a (mu_s, phi) slice per ray point, then read bilinearly per (j, l).
  // first: order 1 from the sun tables; else J from I_src and the ground term from E_src.
  // Writes L[node(i, j, k, l) * nl + w] for all j, l.
  void rayRadiance(size_t i, size_t k, bool first, const double* I_src, const double* E_src,
                   double* L) const;
  void precompute();
  // Refuses, before the orders, a phase function the direction quadrature cannot integrate: the
  // in-scattering integral of p over the sphere, sum_k' W_0[k][k'] (PhaseIntegral), must be 1
  // within kPhaseQuadratureTolerance at every node. A lobe narrower than the grid (|g| -> 1:
  // width ~ 1 - |g| rad) is missed or hit by the quadrature, not integrated, and the orders would
  // diverge or vanish.
  void checkPhaseQuadrature() const;
};

void ScatteringOrdersSolver::Impl::checkPhaseQuadrature() const {
  for (size_t s = 0; s < ns; ++s) {
    double worst = 0;
    for (size_t i = 0; i < grid->nR(); ++i)
      for (size_t k = 0; k < grid->nMu(); ++k) {
        const double e = std::abs(phase->normalisation(s, i, k) - 1.0);
        worst = std::isfinite(e) ? std::max(worst, e) : INFINITY;
      }
    if (!(worst <= kPhaseQuadratureTolerance)) {
      const Component& c = atm.components[scat[s]];
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "--method orders: component '%s': its phase function (g %g) is narrower than the solver's "
                    "direction grid integrates: the integral of the phase function over the sphere is off by %.3g "
                    "at a node (at most %g); use --method pathtrace",
                    c.name.c_str(), c.phase.g, worst, kPhaseQuadratureTolerance);
      throw std::invalid_argument(msg);
    }
  }
}

void ScatteringOrdersSolver::Impl::rayRadiance(size_t i, size_t k, bool first, const double* I_src,
                                               const double* E_src, double* L) const {
  const ScatteringGrid& g = *grid;
  const size_t NS = g.nMuS(), NP = g.nPhi(), nv = ns * nl;
  const double Rb = atm.bottom_radius_m;
  const double r = g.radius(i), mu = g.muNode(i, k);
  const double s_mu = std::sqrt(std::max(1 - mu * mu, 0.0));
  const bool ground = k < g.nMuHalf();
  const double d = ground ? distanceToGround(r, mu, Rb) : distanceToTop(r, mu, atm.top_radius_m);
  // nu for every (j, l), and the phase functions there (order 1).
  std::vector<double> nu(NS * NP), Lr(NS * NP * nl, 0.0), phase_nu;
  for (size_t j = 0; j < NS; ++j)
    for (size_t l = 0; l < NP; ++l) {
      const double mus = g.muS(j);
      nu[j * NP + l] = std::clamp(mu * mus + s_mu * std::sqrt(std::max(1 - mus * mus, 0.0)) * std::cos(g.phi(l)),
                                  -1.0, 1.0);
    }
  if (first) {
    phase_nu.resize(NS * NP * ns);
    for (size_t v = 0; v < NS * NP; ++v)
      for (size_t s = 0; s < ns; ++s) phase_nu[v * ns + s] = evalPhase(atm.components[scat[s]].phase, nu[v]);
  }
  double col0[kMaxComponents], col[kMaxComponents], rho[kMaxComponents];
  std::vector<double> T(nl), sun_t(nl), sun_tmu(nl), slice(first ? 0 : NS * NP * nv), Iv(nv);
  // Columns from the ray origin: col(r, mu) - col(r_t, mu_t) (sky), col(r_t, -mu_t) - col(r, -mu)
  // (ground); the origin's table value is shared by every point.
  columns->toTop(r, ground ? -mu : mu, col0);
  auto transmittance = [&](double t, std::vector<double>& out) {
    const double rt = radiusAt(r, mu, t), mut = muAt(r, mu, t);
    columns->toTop(rt, ground ? -mut : mut, col);
    for (size_t w = 0; w < nl; ++w) {
      double tau = 0;
      for (size_t c = 0; c < nc; ++c) tau += ext[c][w] * std::max(ground ? col[c] - col0[c] : col0[c] - col[c], 0.0);
      out[w] = std::exp(-tau);
    }
  };
  if (d > 0) {
    const auto b = rayBreakpoints(r, mu, d, Rb, levels, opt.transport_max_segment_m);
    for (size_t seg = 0; seg + 1 < b.size(); ++seg) {
      const double a = b[seg], e = b[seg + 1];
      for (size_t q = 0; q < rule.x.size(); ++q) {
        const double t = 0.5 * (a + e) + 0.5 * (e - a) * rule.x[q];
        const double wq = 0.5 * (e - a) * rule.w[q];
        const double rt = radiusAt(r, mu, t), mut = muAt(r, mu, t);
        transmittance(t, T);
        componentDensitiesAtRadius(atm, rt, rho);
        if (!first) {
          // Slice of I_src at (r_t, x(mu_t)) for every (j, l).
          size_t i0, k0;
          double ur, ux;
          g.lookupRadiusMu(rt, mut, ground, i0, ur, k0, ux);
          std::fill(slice.begin(), slice.end(), 0.0);
          for (size_t a2 = 0; a2 < 2; ++a2)
            for (size_t c2 = 0; c2 < 2; ++c2) {
              const double wgt = (a2 ? ur : 1 - ur) * (c2 ? ux : 1 - ux);
              if (wgt == 0) continue;
              for (size_t j = 0; j < NS; ++j) {
                const double* src = I_src + g.node(i0 + a2, j, k0 + c2, 0) * nv;
                double* dst = &slice[j * NP * nv];
                for (size_t v = 0; v < NP * nv; ++v) dst[v] += wgt * src[v];
              }
            }
        }
        for (size_t j = 0; j < NS; ++j)
          for (size_t l = 0; l < NP; ++l) {
            const size_t jl = j * NP + l;
            const double must = std::clamp((r * g.muS(j) + t * nu[jl]) / rt, -1.0, 1.0);
            double* out = &Lr[jl * nl];
            if (first) {
              sun->lookup(rt, must, sun_t.data(), sun_tmu.data());
              for (size_t w = 0; w < nl; ++w) {
                double src = 0;
                for (size_t s = 0; s < ns; ++s)
                  src += rho[scat[s]] * atm.components[scat[s]].sigma_s[w] * phase_nu[jl * ns + s];
                src *= atm.solar_irradiance[w] * sun_t[w];
                for (size_t c = 0; c < nc; ++c) src += rho[c] * atm.components[c].sigma_e[w];
                out[w] += wq * T[w] * src;
              }
            } else {
              size_t j0, l0;
              double us, up;
              g.lookupSunAzimuth(mut, must, nu[jl], j0, us, l0, up);
              const double* p00 = &slice[(j0 * NP + l0) * nv];
              const double* p01 = &slice[(j0 * NP + l0 + 1) * nv];
              const double* p10 = &slice[((j0 + 1) * NP + l0) * nv];
              const double* p11 = &slice[((j0 + 1) * NP + l0 + 1) * nv];
              for (size_t v = 0; v < nv; ++v)
                Iv[v] = lerpSun((1 - up) * p00[v] + up * p01[v], (1 - up) * p10[v] + up * p11[v], us);
              for (size_t w = 0; w < nl; ++w) {
                double src = 0;
                for (size_t s = 0; s < ns; ++s)
                  src += rho[scat[s]] * atm.components[scat[s]].sigma_s[w] * Iv[s * nl + w];
                out[w] += wq * T[w] * src;
              }
            }
          }
      }
    }
  }
  if (ground) {
    // Lambertian ground at the end of the ray: (albedo / pi) E, seen through T(x, x_g).
    if (d > 0) {
      transmittance(d, T);
    } else {
      std::fill(T.begin(), T.end(), 1.0);
    }
    for (size_t j = 0; j < NS; ++j)
      for (size_t l = 0; l < NP; ++l) {
        const size_t jl = j * NP + l;
        const double mu_s_g = std::clamp((r * g.muS(j) + d * nu[jl]) / Rb, -1.0, 1.0);
        for (size_t w = 0; w < nl; ++w) {
          double E;
          if (first) {
            if (w == 0) sun->lookup(Rb, mu_s_g, sun_t.data(), sun_tmu.data());
            E = atm.solar_irradiance[w] * sun_tmu[w];
          } else {
            size_t j0;
            double u;
            g.muSWeights(mu_s_g, j0, u);
            E = lerpSun(E_src[j0 * nl + w], E_src[(j0 + 1) * nl + w], u);
          }
          Lr[jl * nl + w] += T[w] * atm.ground_albedo[w] / std::numbers::pi * E;
        }
      }
  }
  for (size_t j = 0; j < NS; ++j)
    for (size_t l = 0; l < NP; ++l)
      for (size_t w = 0; w < nl; ++w) L[g.node(i, j, k, l) * nl + w] = Lr[(j * NP + l) * nl + w];
}

void ScatteringOrdersSolver::Impl::precompute() {
  const auto t0 = std::chrono::steady_clock::now();
  const int threads = opt.threads;
  auto say = [&](const char* fmt, auto... args) {
    if (!opt.progress) return;
    std::fprintf(stderr, "[orders %7.1f s] ", seconds(t0));
    std::fprintf(stderr, fmt, args...);
    std::fprintf(stderr, "\n");
  };
  grid = std::make_unique<ScatteringGrid>(atm.bottom_radius_m, atm.top_radius_m, opt.grid);
  columns = std::make_unique<ColumnTable>(atm, opt.table_r, opt.table_x, threads);
  sun = std::make_unique<SunTable>(atm, *columns, opt.table_r, opt.table_sun_u, threads);
  say("transmittance and sun tables done");
  std::vector<PhaseFunction> phases;
  for (size_t s : scat) phases.push_back(atm.components[s].phase);
  phase = std::make_unique<PhaseIntegral>(*grid, phases, threads);
  checkPhaseQuadrature();
  say("phase integrals done (%zu phase functions, %zu x %zu directions per node)", ns,
      grid->nMu(), grid->nPhi());
  levels = altitudeLevels(atm, opt.transport_level_fraction, opt.transport_max_step_m);
  rule = gaussLegendre(opt.transport_gauss);

  const ScatteringGrid& g = *grid;
  const size_t blocks = g.nR() * g.nMuS();
  const size_t per_block = g.nMu() * g.nPhi();
  const size_t nodes = g.nodeCount();
  std::vector<double> I_prev(nodes * ns * nl, 0.0), I_next(nodes * ns * nl, 0.0);
  std::vector<double> E_prev(g.nMuS() * nl, 0.0), E_next(g.nMuS() * nl, 0.0);
  I_total.assign(nodes * ns * nl, 0.0);
  E_total.assign(g.nMuS() * nl, 0.0);
  std::vector<double> block_sum(blocks * nl, 0.0);
  std::vector<double> L_grid(nodes * nl, 0.0);  // L_n at the nodes
  std::vector<double> accumulated(nl, 0.0), previous(nl, 0.0);

  const int last = opt.max_orders > 0 ? opt.max_orders - 1 : opt.order_cap;  // last L_n on the grid
  int n = 1;
  double q = 0;  // ratio of successive orders (grid sums), for the residual estimate
  for (;; ++n) {
    const bool first = n == 1;
    parallelFor(g.nR() * g.nMu(), threads, [&](size_t ray) {
      rayRadiance(ray / g.nMu(), ray % g.nMu(), first, I_prev.data(), E_prev.data(), L_grid.data());
    });
    parallelFor(blocks, threads, [&](size_t b) {
      const size_t i = b / g.nMuS(), j = b % g.nMuS();
      const double* L = &L_grid[g.node(i, j, 0, 0) * nl];
      phase->apply(i, L, nl, &I_next[g.node(i, j, 0, 0) * ns * nl]);
      for (size_t w = 0; w < nl; ++w) {
        double s = 0;
        for (size_t p = 0; p < per_block; ++p) s += L[p * nl + w];
        block_sum[b * nl + w] = s;
        if (i == 0) E_next[j * nl + w] = phase->upperIrradiance(0, L, nl, w);
      }
    });
    double fraction = 0, ratio = 0;
    for (size_t w = 0; w < nl; ++w) {
      double s = 0;
      for (size_t b = 0; b < blocks; ++b) s += block_sum[b * nl + w];
      accumulated[w] += s;
      if (!first && accumulated[w] > 0) fraction = std::max(fraction, s / accumulated[w]);
      if (!first && previous[w] > 0) ratio = std::max(ratio, s / previous[w]);
      previous[w] = s;
    }
    for (size_t v = 0; v < I_total.size(); ++v) I_total[v] += I_next[v];
    for (size_t v = 0; v < E_total.size(); ++v) E_total[v] += E_next[v];
    std::swap(I_prev, I_next);
    std::swap(E_prev, E_next);
    if (!first) {
      report.order_fraction.push_back(fraction);
      q = ratio;
      say("order %d adds %.4f%% of orders 1..%d (grid sum)", n, 100 * fraction, n);
    } else {
      say("order 1 on the grid done");
    }
    // A physical medium loses energy at every order (albedo <= 1, light escapes): successive
    // orders shrink. Growth means the discrete operator is not the medium's (a backstop for what
    // checkPhaseQuadrature cannot see); its answers would be meaningless, so none is given.
    if (n >= 3 && !(ratio < kDivergentOrderRatio))
      throw std::runtime_error("scattering orders: order " + std::to_string(n) + " is " + std::to_string(ratio) +
                               " times order " + std::to_string(n - 1) +
                               " (a physical medium gives < 1): the solve diverges; use --method pathtrace");
    const bool converged = opt.max_orders < 0 && !first && fraction < opt.convergence;
    if (n >= last || converged) break;
  }
  // The answers include order n + 1 (sourced by I[L_n]); omitted: n + 2, ... ~ geometric.
  report.orders = n + 1;
  const double f_last = report.order_fraction.empty() ? 0 : report.order_fraction.back();
  report.residual_estimate = q > 0 && q < 1 ? f_last * q * q / (1 - q) : (q >= 1 ? INFINITY : 0);
  if (opt.max_orders < 0 && n >= opt.order_cap)
    std::fprintf(stderr, "sky-ref: warning: scattering orders stopped at the cap of %d orders before converging\n",
                 opt.order_cap);
  report.precompute_seconds = seconds(t0);
  say("done: orders 1..%d, estimated residual %.3g (relative)", report.orders, report.residual_estimate);
}

ScatteringOrdersSolver::ScatteringOrdersSolver(const Atmosphere& atm, const OrdersOptions& opt)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.atm = atm;
  m.opt = opt;
  m.nl = atm.wavelengths_nm.size();
  m.nc = atm.components.size();
  if (m.nc > kMaxComponents) throw std::invalid_argument("components: at most 16 are supported");
  if (m.nl > 64) throw std::invalid_argument("--wavelengths: at most 64 per orders solve");
  if (opt.max_orders == 0 || opt.max_orders < -1) throw std::invalid_argument("--orders must be >= 1 or all");
  for (size_t c = 0; c < m.nc; ++c) {
    m.ext.push_back(componentExtinction(atm.components[c]));
    if (std::any_of(atm.components[c].sigma_s.begin(), atm.components[c].sigma_s.end(),
                    [](double v) { return v > 0; }))
      m.scat.push_back(c);
  }
  m.ns = m.scat.size();
  if (opt.max_orders == 1) return;  // single scattering needs no grid
  if (!isSphericallySymmetric(atm))
    throw std::invalid_argument(
        "--method orders: a density.type grid component breaks spherical symmetry; use "
        "--method pathtrace or --orders 1");
  if (m.ns == 0) {
    m.report.orders = opt.max_orders > 0 ? opt.max_orders : 1;
    return;
  }
  m.precompute();
}

ScatteringOrdersSolver::~ScatteringOrdersSolver() = default;

const OrdersReport& ScatteringOrdersSolver::report() const { return impl_->report; }
const Atmosphere& ScatteringOrdersSolver::atmosphere() const { return impl_->atm; }

double ScatteringOrdersSolver::phaseNormalisation(size_t s, size_t i, size_t k) const {
  return impl_->phase ? impl_->phase->normalisation(s, i, k) : 0.0;
}

SkyRadiance ScatteringOrdersSolver::radiance(const ViewQuery& q) const {
  const Impl& m = *impl_;
  const Atmosphere& atm = m.atm;
  const ViewRay ray = makeViewRay(atm, q);
  std::vector<double> total;
  const auto nodes = viewRayNodes(atm, ray, m.opt.query, total);
  SkyRadiance out;
  out.single_scattering = singleScatteringAlongRay(atm, ray, nodes, total);
  out.radiance = out.single_scattering;
  out.transmittance.assign(m.nl, ray.in_atmosphere ? 0.0 : 1.0);
  if (ray.in_atmosphere && !ray.hits_ground) {
    const Spectrum tau = opticalDepthFromColumns(atm, total);
    for (size_t w = 0; w < m.nl; ++w) out.transmittance[w] = std::exp(-tau[w]);
  }
  if (!m.grid || !ray.in_atmosphere) return out;
  // Orders >= 2: integral of T sum_s sigma_s rho_s I_total along the exact ray, plus the ground.
  const ScatteringGrid& g = *m.grid;
  std::vector<double> rho(m.nc), Iv(m.ns * m.nl), lo(Iv.size()), hi(Iv.size());
  for (const RayNode& n : nodes) {
    const Spectrum tau = opticalDepthFromColumns(atm, n.column);
    componentDensitiesAtRadius(atm, n.r, rho.data());
    size_t i0, k0, j0, l0;
    double ur, ux, us, up;
    g.lookupRadiusMu(n.r, n.mu, ray.hits_ground, i0, ur, k0, ux);
    g.lookupSunAzimuth(n.mu, n.mu_s, ray.nu, j0, us, l0, up);
    // Multilinear in (r, x, phi), then lerpSun in mu_s.
    std::fill(lo.begin(), lo.end(), 0.0);
    std::fill(hi.begin(), hi.end(), 0.0);
    for (size_t a = 0; a < 2; ++a)
      for (size_t c = 0; c < 2; ++c)
        for (size_t d = 0; d < 2; ++d) {
          const double wgt = (a ? ur : 1 - ur) * (c ? ux : 1 - ux) * (d ? up : 1 - up);
          if (wgt == 0) continue;
          const double* p0 = &m.I_total[g.node(i0 + a, j0, k0 + c, l0 + d) * m.ns * m.nl];
          const double* p1 = &m.I_total[g.node(i0 + a, j0 + 1, k0 + c, l0 + d) * m.ns * m.nl];
          for (size_t v = 0; v < Iv.size(); ++v) {
            lo[v] += wgt * p0[v];
            hi[v] += wgt * p1[v];
          }
        }
    for (size_t v = 0; v < Iv.size(); ++v) Iv[v] = lerpSun(lo[v], hi[v], us);
    for (size_t w = 0; w < m.nl; ++w) {
      double src = 0;
      for (size_t s = 0; s < m.ns; ++s)
        src += rho[m.scat[s]] * atm.components[m.scat[s]].sigma_s[w] * Iv[s * m.nl + w];
      out.radiance[w] += n.weight * std::exp(-tau[w]) * src;
    }
  }
  if (ray.hits_ground) {
    const double Rb = atm.bottom_radius_m;
    const double mu_s_g = std::clamp((ray.r * ray.mu_s + ray.length * ray.nu) / Rb, -1.0, 1.0);
    size_t j0;
    double u;
    g.muSWeights(mu_s_g, j0, u);
    const Spectrum tau = opticalDepthFromColumns(atm, total);
    for (size_t w = 0; w < m.nl; ++w) {
      const double E = lerpSun(m.E_total[j0 * m.nl + w], m.E_total[(j0 + 1) * m.nl + w], u);
      out.radiance[w] += std::exp(-tau[w]) * atm.ground_albedo[w] / std::numbers::pi * E;
    }
  }
  return out;
}

SkyIrradiance ScatteringOrdersSolver::irradiance(double altitude_m, double sun_zenith) const {
  const Impl& m = *impl_;
  const Atmosphere& atm = m.atm;
  SkyIrradiance out;
  const double r = atm.bottom_radius_m + altitude_m;
  out.direct = directIrradiance(atm, r, std::cos(sun_zenith));
  out.diffuse.assign(m.nl, 0.0);
  // E = integral_0^1 mu dmu integral_0^{2pi} L dphi = 2 integral_0^1 mu dmu integral_0^pi L dphi
  // (L even in azimuth). mu: Gauss-Legendre 16 on [0, 1]; phi: Gauss-Legendre 24 on [0, pi].
  static const GaussLegendreRule gm = gaussLegendre(16), gp = gaussLegendre(24);
  const double pi = std::numbers::pi;
  std::vector<ViewQuery> qs;
  std::vector<double> wq;
  for (size_t a = 0; a < gm.x.size(); ++a)
    for (size_t b = 0; b < gp.x.size(); ++b) {
      const double mu = 0.5 * (1 + gm.x[a]);
      ViewQuery q{altitude_m, sun_zenith, std::acos(mu), 0.5 * pi * (1 + gp.x[b])};
      qs.push_back(q);
      wq.push_back(2 * 0.5 * gm.w[a] * mu * 0.5 * pi * gp.w[b]);
    }
  std::vector<Spectrum> L(qs.size());
  parallelFor(qs.size(), m.opt.threads, [&](size_t i) { L[i] = radiance(qs[i]).radiance; });
  for (size_t i = 0; i < qs.size(); ++i)
    for (size_t w = 0; w < m.nl; ++w) out.diffuse[w] += wq[i] * L[i][w];
  return out;
}

}  // namespace sky::ref
