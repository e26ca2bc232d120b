#include "path_tracer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "delta_tracking.h"
#include "geometry.h"
#include "mc_common.h"
#include "phase.h"
#include "shadow_forcing.h"
#include "single_scattering.h"

namespace sky::ref {
namespace {

using mc::Tally;
using mc::operator+;
using mc::operator*;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kMaxComponents = 16;
constexpr int kViewTableIntervals = 1024;

// Everything a path needs, precomputed once per query: unit-density coefficients per wavelength
// (sigma_t[c][l], sigma_s[c][l]), the trackers, the sun, and the view ray's sampling table.
struct Scene {
  const Atmosphere* atm = nullptr;
  size_t n_comp = 0, n_wl = 0;
  std::vector<std::vector<double>> sigma_t, sigma_s;  // [component][wavelength]
  std::vector<TrackedComponent> tracked;
  Vec3 sun_dir;
  double cos_sun_radius = 1;
  double rb = 0, rt = 0;
  int max_orders = -1;
  std::shared_ptr<const ShadowForcing> shadow;  // null: delta tracking everywhere
};

// Per-thread buffers of a path.
struct PathScratch {
  std::vector<MajorantPiece> pieces;
  ForcedSegment segment;
};

struct CameraRay {
  TrackRay ray;
  bool in_atmosphere = false;  // false: the view ray misses the shell
  double t_in = 0, t_out = 0;
  bool hits_ground = false;
  // Per wavelength: cumulative distribution over kViewTableIntervals equal intervals of
  // [t_in, t_out] of q ~ sigma_s T (plus a floor), for the forced in-scattering point.
  std::vector<std::vector<double>> cdf;
};

void densitiesAt(const Scene& s, const TrackRay& ray, double t, double* rho) {
  for (size_t c = 0; c < s.n_comp; ++c) rho[c] = trackedDensity(s.tracked[c], ray, t);
}

double sigmaSAt(const Scene& s, const double* rho, size_t l) {
  double v = 0;
  for (size_t c = 0; c < s.n_comp; ++c) v += rho[c] * s.sigma_s[c][l];
  return v;
}
double sigmaTAt(const Scene& s, const double* rho, size_t l) {
  double v = 0;
  for (size_t c = 0; c < s.n_comp; ++c) v += rho[c] * s.sigma_t[c][l];
  return v;
}

// Transmittance estimate over [ta, tb] of the ray, product over components (each by residual
// ratio tracking: the components' optical depths add, their estimates are independent).
double transmittance(const Scene& s, size_t l, const TrackRay& ray, double ta, double tb, Rng& rng,
                     TrackingStats& st, std::vector<MajorantPiece>& scratch) {
  double T = 1;
  for (size_t c = 0; c < s.n_comp && T > 0; ++c)
    T *= estimateTransmittance(s.tracked[c], s.sigma_t[c][l], ray, ta, tb, rng, st, scratch);
  return T;
}

// Transmittance from x to the top of the atmosphere along unit w (0 if the ground is in the way).
double shadowTransmittance(const Scene& s, size_t l, const Vec3& x, const Vec3& w, Rng& rng,
                            TrackingStats& st, std::vector<MajorantPiece>& scratch) {
  const double r = std::max(mc::length(x), s.rb);
  const double mu = std::clamp(mc::dot(x, w) / r, -1.0, 1.0);
  if (rayHitsGround(r, mu, s.rb)) return 0.0;
  return transmittance(s, l, TrackRay(x, w), 0.0, distanceToTop(r, mu, s.rt), rng, st, scratch);
}

// Phase function mixed over components by their scattering coefficients at the point.
double mixturePhase(const Scene& s, const double* rho, size_t l, double cos_theta) {
  double num = 0, den = 0;
  for (size_t c = 0; c < s.n_comp; ++c) {
    const double b = rho[c] * s.sigma_s[c][l];
    if (b <= 0) continue;
    num += b * evalPhase(s.atm->components[c].phase, cos_theta);
    den += b;
  }
  return den > 0 ? num / den : 0.0;
}

// One path from a first vertex (in the medium, or on the ground) whose weight already carries
// the vertex's albedo factor. Returns the radiance it scores (per unit E_sun... times E_sun).
// The forced, sun-aware collision pdf (shadow_forcing.h) on the segment x + t d, t in [0, t_end],
// for wavelength l; false if no interval sees the sun (then the caller delta-tracks).
bool buildForcedSegment(const Scene& s, size_t l, const TrackRay& ray, double t_end, ForcedSegment& seg) {
  constexpr int K = ShadowForcing::kIntervals;
  // Pieces between the segment's start, its lowest point (where the density peaks), the exit
  // from the shadow (where the lit part begins: its penumbra edge must fall in a narrow
  // interval) and its end; K / (number of pieces) intervals each, dense at the piece's start
  // (edges a + (b - a) (u + u^2) / 2).
  const double t_low = -(ray.o.x * ray.d.x + ray.o.y * ray.d.y + ray.o.z * ray.d.z);
  const double t_lit = s.shadow->shadowExit(ray.o, ray.d, s.sun_dir, t_end);
  double cuts[4] = {0, 0, 0, t_end};
  int n_cuts = 1;
  for (double c : {t_low, t_lit})
    if (c > 1e-6 * t_end && c < (1 - 1e-6) * t_end) cuts[n_cuts++] = c;
  if (n_cuts == 3 && cuts[1] > cuts[2]) std::swap(cuts[1], cuts[2]);
  cuts[n_cuts] = t_end;
  const int pieces = n_cuts, per = K / pieces;
  seg.t.clear();
  for (int p = 0; p < pieces; ++p) {
    const int n = p + 1 == pieces ? K - per * (pieces - 1) : per;
    for (int i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / n;
      seg.t.push_back(cuts[p] + (cuts[p + 1] - cuts[p]) * 0.5 * (u + u * u));
    }
  }
  seg.t.push_back(t_end);
  // f = sigma_s T~ at the edges (T~ by the trapezoid rule), T~_sun at the edges.
  double rho[kMaxComponents], f[K + 1], ts[K + 1];
  double tau = 0, sig_prev = 0;
  for (int i = 0; i <= K; ++i) {
    const double t = seg.t[static_cast<size_t>(i)];
    densitiesAt(s, ray, t, rho);
    const double sig_t = sigmaTAt(s, rho, l);
    if (i > 0) tau += 0.5 * (sig_prev + sig_t) * (t - seg.t[static_cast<size_t>(i) - 1]);
    sig_prev = sig_t;
    f[i] = sigmaSAt(s, rho, l) * std::exp(-tau);
    const Vec3 p = ray.at(t);
    const double r = mc::length(p);
    ts[i] = f[i] > 0 ? s.shadow->sunTransmittance(l, r, mc::dot(p, s.sun_dir) / r) : 0.0;
  }
  seg.transmittance_end = std::exp(-tau);
  // Per interval the shape f_i exp(-kappa (t - t_i)) through both end values (exact for an
  // exponential), its mass m_i, and the sun's share by the mean of its end values.
  seg.kappa.resize(K);
  seg.cdf.assign(K + 1, 0.0);
  double mass[K], mass_sun[K], sum_view = 0, sum_sun = 0;
  for (int i = 0; i < K; ++i) {
    const double dt = seg.t[static_cast<size_t>(i) + 1] - seg.t[static_cast<size_t>(i)];
    double kappa = 0, m = 0.5 * (f[i] + f[i + 1]) * dt;
    if (f[i] > 0 && f[i + 1] > 0 && dt > 0) {
      kappa = std::log(f[i] / f[i + 1]) / dt;
      if (std::abs(kappa * dt) > 1e-6) m = (f[i] - f[i + 1]) / kappa;
    }
    seg.kappa[static_cast<size_t>(i)] = kappa;
    mass[i] = m;
    mass_sun[i] = m * 0.5 * (ts[i] + ts[i + 1]);
    sum_view += mass[i];
    sum_sun += mass_sun[i];
  }
  if (!(sum_sun > 0) || !(sum_view > 0)) return false;
  double acc = 0;
  for (int i = 0; i < K; ++i) {
    acc += 1e-3 / K + 0.5 * mass[i] / sum_view + 0.5 * mass_sun[i] / sum_sun;
    seg.cdf[static_cast<size_t>(i) + 1] = acc;
  }
  for (double& c : seg.cdf) c /= acc;
  return true;
}

double tracePath(const Scene& s, size_t l, Vec3 x, Vec3 d, bool on_ground, double* rho, double w,
                 Rng& rng, TrackingStats& st, PathScratch& ps) {
  std::vector<MajorantPiece>& scratch = ps.pieces;
  const double e_sun = s.atm->solar_irradiance[l];
  const double albedo = s.atm->ground_albedo[l];
  const double rr_threshold = 0.1 * w;
  double L = 0;
  for (int order = 1;; ++order) {
    // Next-event estimation towards a point of the sun's disc.
    const Vec3 ws = mc::sampleCone(s.sun_dir, s.cos_sun_radius, rng.uniform(), rng.uniform());
    if (on_ground) {
      const Vec3 n = mc::normalize(x);
      const double cos_s = mc::dot(n, ws);
      if (cos_s > 0)
        L += w * e_sun * std::numbers::inv_pi * cos_s *
             shadowTransmittance(s, l, x, ws, rng, st, scratch);
    } else {
      const double p = mixturePhase(s, rho, l, mc::dot(ws, d));
      if (p > 0) L += w * e_sun * p * shadowTransmittance(s, l, x, ws, rng, st, scratch);
    }
    if (s.max_orders >= 0 && order >= s.max_orders) break;
    if (!mc::russianRoulette(w, rr_threshold, rng)) break;
    // New direction. From an umbra vertex, with probability kGuideShare a guided direction
    // (shadow_forcing.h), weighted by kernel / (mixture pdf) (one-sample MIS, balance heuristic).
    const Vec3 d_in = d;
    const double r_v = on_ground ? s.rb : std::max(mc::length(x), s.rb);
    const bool umbra = s.shadow && s.shadow->inUmbra(r_v, mc::dot(x, s.sun_dir) / mc::length(x));
    const double share = ShadowForcing::kGuideShare;
    if (umbra && rng.uniform() < share) {
      d = s.shadow->sampleGuide(mc::normalize(x), r_v, s.sun_dir, on_ground, rng.uniform(), rng.uniform());
    } else if (on_ground) {
      d = mc::sampleCosineHemisphere(mc::normalize(x), rng.uniform(), rng.uniform());
    } else {
      // Pick the scattering component by sigma_s, then its phase function: the direction pdf is
      // the mixture phase, which cancels the mixture in the scattering kernel.
      double total = 0;
      for (size_t c = 0; c < s.n_comp; ++c) total += rho[c] * s.sigma_s[c][l];
      double u = rng.uniform() * total;
      size_t pick = 0;
      for (size_t c = 0; c < s.n_comp; ++c) {
        const double b = rho[c] * s.sigma_s[c][l];
        if (b > 0) pick = c;
        if (u < b) break;
        u -= b;
      }
      const double cos_theta =
          samplePhaseCos(s.atm->components[pick].phase, rng.uniform(), rng.uniform());
      d = mc::rotateAbout(d, cos_theta, 2 * std::numbers::pi * rng.uniform());
    }
    if (umbra) {
      const Vec3 n = mc::normalize(x);
      const double kernel = on_ground ? std::max(mc::dot(d, n), 0.0) * std::numbers::inv_pi
                                      : mixturePhase(s, rho, l, mc::dot(d, d_in));
      const double pdf = (1 - share) * kernel + share * s.shadow->guidePdf(n, r_v, s.sun_dir, on_ground, d);
      w *= pdf > 0 ? kernel / pdf : 0.0;
      { static const double dbg = getenv("PTDBG") ? atof(getenv("PTDBG")) : 0; if (dbg > 0 && kernel/pdf > 2.01) std::fprintf(stderr, "  guide factor %g\n", kernel/pdf); }
      if (!(w > 0)) break;
    }
    // Free flight to the next collision (first real collision over all components) or to the
    // boundary of the shell.
    const double r = on_ground ? s.rb : std::max(mc::length(x), s.rb);
    const double mu = std::clamp(mc::dot(x, d) / mc::length(x), -1.0, 1.0);
    const bool to_ground = rayHitsGround(r, mu, s.rb);
    const double t_end = to_ground ? distanceToGround(r, mu, s.rb) : distanceToTop(r, mu, s.rt);
    const TrackRay ray(x, d);
    if (s.shadow) {
      const double r_x = std::max(mc::length(x), s.rb);
      if (s.shadow->inUmbra(r_x, mc::dot(x, s.sun_dir) / r_x) &&
          s.shadow->segmentLeavesUmbra(x, d, t_end, s.sun_dir) && buildForcedSegment(s, l, ray, t_end, ps.segment)) {
        // Forced collision: the ground with probability P_g, else a medium point from q.
        const double p_ground = to_ground ? std::clamp(ps.segment.transmittance_end, 0.05, 0.95) : 0.0;
        if (rng.uniform() < p_ground) {
          w *= transmittance(s, l, ray, 0.0, t_end, rng, st, scratch) / p_ground * albedo;
          x = s.rb * mc::normalize(ray.at(t_end));
          on_ground = true;
        } else {
          double pdf = 0;
          const double u1 = rng.uniform(), u2 = rng.uniform();
          const double t = ps.segment.sample(u1, u2, pdf);
          const double T = transmittance(s, l, ray, 0.0, t, rng, st, scratch);
          x = ray.at(t);
          densitiesAt(s, ray, t, rho);
          w *= pdf > 0 ? T * sigmaSAt(s, rho, l) / (pdf * (1 - p_ground)) : 0.0;
          { static const double dbg = getenv("PTDBG") ? atof(getenv("PTDBG")) : 0; const double f = pdf > 0 ? T * sigmaSAt(s, rho, l) / (pdf * (1 - p_ground)) : 0.0; if (dbg > 0 && f > 3) std::fprintf(stderr, "  forced factor %g at t=%g of %g (t_lit %g) r-R=%g T=%g\n", f, t, t_end, s.shadow->shadowExit(ray.o, ray.d, s.sun_dir, t_end), mc::length(x)-s.rb, T); }
          on_ground = false;
        }
        if (!(w > 0)) break;
        continue;
      }
    }
    double t_hit = t_end;
    bool collided = false;
    for (size_t c = 0; c < s.n_comp; ++c) {
      const double t = sampleFreeFlight(s.tracked[c], s.sigma_t[c][l], ray, 0.0, t_hit, rng, st,
                                        scratch);
      if (t < t_hit) {
        t_hit = t;
        collided = true;
      }
    }
    if (collided) {
      x = ray.at(t_hit);
      densitiesAt(s, ray, t_hit, rho);
      const double sig_t = sigmaTAt(s, rho, l);
      w *= sig_t > 0 ? sigmaSAt(s, rho, l) / sig_t : 0.0;
      on_ground = false;
    } else if (to_ground) {
      x = s.rb * mc::normalize(ray.at(t_end));
      w *= albedo;
      on_ground = true;
    } else {
      break;  // escaped to space
    }
    if (!(w > 0)) break;
  }
  return L;
}

CameraRay makeCameraRay(const Scene& s, const ViewQuery& q) {
  CameraRay v;
  const Vec3 o{0, 0, s.rb + q.altitude_m};
  const double st = std::sin(q.view_zenith);
  const Vec3 d{st * std::cos(q.view_azimuth), st * std::sin(q.view_azimuth), std::cos(q.view_zenith)};
  v.ray = TrackRay(o, d);
  double t_entry = 0, r_entry = 0, mu_entry = 0;
  const double r0 = o.z, mu0 = std::clamp(d.z, -1.0, 1.0);
  if (!enterAtmosphere(r0, mu0, s.rt, t_entry, r_entry, mu_entry)) return v;
  v.in_atmosphere = true;
  v.t_in = t_entry;
  v.hits_ground = rayHitsGround(r_entry, mu_entry, s.rb);
  v.t_out = t_entry + (v.hits_ground ? distanceToGround(r_entry, mu_entry, s.rb)
                                     : distanceToTop(r_entry, mu_entry, s.rt));
  // The sampling table, by the midpoint rule on equal intervals: a defensive mixture of
  // sigma_s T_view (where multiple scattering comes from) and sigma_s T_view T_sun (single
  // scattering; T_sun from the quadrature of single_scattering.h, 0 in the planet's shadow, which
  // matters at twilight), plus a floor of 1e-3 of the mean so that q > 0 wherever the midpoints
  // miss the medium. It only shapes the pdf: any positive pdf gives an unbiased estimate.
  const int K = kViewTableIntervals;
  const double dt = (v.t_out - v.t_in) / K;
  std::vector<double> rho(s.n_comp);
  v.cdf.assign(s.n_wl, std::vector<double>(static_cast<size_t>(K) + 1, 0.0));
  std::vector<std::vector<double>> p_view(s.n_wl, std::vector<double>(static_cast<size_t>(K)));
  std::vector<std::vector<double>> p_sun = p_view;
  std::vector<double> tau(s.n_wl, 0.0);
  for (int i = 0; i < K; ++i) {
    const double t = v.t_in + (i + 0.5) * dt;
    densitiesAt(s, v.ray, t, rho.data());
    const Vec3 x = v.ray.at(t);
    const double r = mc::length(x);
    const Spectrum t_sun =
        transmittanceToSpace(*s.atm, std::max(r, s.rb), std::clamp(mc::dot(x, s.sun_dir) / r, -1.0, 1.0));
    for (size_t l = 0; l < s.n_wl; ++l) {
      const double sig_t = sigmaTAt(s, rho.data(), l);
      const double f = sigmaSAt(s, rho.data(), l) * std::exp(-tau[l] - 0.5 * sig_t * dt) * dt;
      p_view[l][static_cast<size_t>(i)] = f;
      p_sun[l][static_cast<size_t>(i)] = f * t_sun[l];
      tau[l] += sig_t * dt;
    }
  }
  for (size_t l = 0; l < s.n_wl; ++l) {
    double sum_view = 0, sum_sun = 0;
    for (int i = 0; i < K; ++i) {
      sum_view += p_view[l][static_cast<size_t>(i)];
      sum_sun += p_sun[l][static_cast<size_t>(i)];
    }
    double acc = 0;
    for (int i = 0; i < K; ++i) {
      const double weight = 1e-3 / K + (sum_view > 0 ? 0.5 * p_view[l][static_cast<size_t>(i)] / sum_view : 0.5 / K) +
                 (sum_sun > 0 ? 0.5 * p_sun[l][static_cast<size_t>(i)] / sum_sun : 0.5 / K);
      acc += weight;
      v.cdf[l][static_cast<size_t>(i) + 1] = acc;
    }
    for (double& c : v.cdf[l]) c /= acc;
  }
  return v;
}

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

Scene makeScene(const Atmosphere& atm, const ViewQuery& q, const PathTraceOptions& o) {
  Scene s;
  s.atm = &atm;
  s.n_comp = atm.components.size();
  s.n_wl = atm.wavelengths_nm.size();
  if (s.n_comp > kMaxComponents)
    throw std::invalid_argument("path tracer: at most " + std::to_string(kMaxComponents) +
                                " components");
  if (atm.solar_irradiance.size() != s.n_wl || atm.ground_albedo.size() != s.n_wl)
    throw std::invalid_argument("path tracer: solar_irradiance and ground_albedo need one value "
                                "per wavelength");
  s.rb = atm.bottom_radius_m;
  s.rt = atm.top_radius_m;
  if (!(s.rb > 0 && s.rt > s.rb))
    throw std::invalid_argument("path tracer: need 0 < bottom_radius_m < top_radius_m");
  for (const Component& c : atm.components) {
    if (c.sigma_a.size() != s.n_wl || c.sigma_s.size() != s.n_wl)
      throw std::invalid_argument("component " + c.name + ": sigma_a and sigma_s need one value "
                                  "per wavelength");
    validatePhase(c.phase);
    std::vector<double> st(s.n_wl), ss(s.n_wl);
    for (size_t l = 0; l < s.n_wl; ++l) {
      ss[l] = c.sigma_s[l];
      st[l] = c.sigma_a[l] + c.sigma_s[l];
    }
    s.sigma_t.push_back(st);
    s.sigma_s.push_back(ss);
    s.tracked.push_back(makeTrackedComponent(c.density, s.rb, s.rt, o.majorant_scale));
  }
  s.sun_dir = {std::sin(q.sun_zenith), 0.0, std::cos(q.sun_zenith)};
  s.cos_sun_radius = std::cos(atm.sun_angular_radius_rad);
  s.max_orders = o.max_orders;
  // The twilight strategy only where some vertex can be in the umbra: the sun below the
  // horizon of the atmosphere's top seen from somewhere, i.e. always unless switched off.
  if (o.shadow_forcing) s.shadow = std::make_shared<ShadowForcing>(atm, s.sigma_t, threadCount(o.threads));
  return s;
}

}  // namespace

RadianceEstimate pathTraceRadiance(const Atmosphere& atm, const ViewQuery& query,
                                   const PathTraceOptions& options) {
  if (options.samples < 1) throw std::invalid_argument("samples must be >= 1");
  if (options.max_orders < -1) throw std::invalid_argument("max_orders must be >= -1");
  if (!(options.target_rel_error >= 0))
    throw std::invalid_argument("target_rel_error must be >= 0");
  if (!(query.altitude_m >= 0) || !std::isfinite(query.altitude_m))
    throw std::invalid_argument("altitude_m must be >= 0 (camera at or above the ground)");
  if (!std::isfinite(query.sun_zenith) || !std::isfinite(query.view_zenith) ||
      !std::isfinite(query.view_azimuth))
    throw std::invalid_argument("view and sun angles must be finite");
  const Scene s = makeScene(atm, query, options);
  const CameraRay view = makeCameraRay(s, query);
  const size_t n_wl = s.n_wl;
  // Channels: radiance[l], transmittance[l], then violation and tentative counters.
  const size_t ch_violations = 2 * n_wl, ch_tentative = 2 * n_wl + 1;

  auto body = [&](long first, long last, Tally& tally) {
    TrackingStats st;
    PathScratch ps;
    std::vector<MajorantPiece>& scratch = ps.pieces;
    double rho[kMaxComponents];
    for (long i = first; i < last; ++i) {
      for (size_t l = 0; l < n_wl; ++l) {
        Rng rng(options.seed, static_cast<std::uint64_t>(i) * n_wl + l);
        double L = 0, T_view = 1;
        if (view.in_atmosphere) {
          const auto& cdf = view.cdf[l];
          // Forced in-scattering point t ~ q (piecewise constant).
          const double u = rng.uniform();
          const size_t k = std::min<size_t>(
              static_cast<size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin()) - 1,
              kViewTableIntervals - 1);
          const double dt = (view.t_out - view.t_in) / kViewTableIntervals;
          const double t = view.t_in + (static_cast<double>(k) + rng.uniform()) * dt;
          const double q = (cdf[k + 1] - cdf[k]) / dt;
          const double T_a = transmittance(s, l, view.ray, view.t_in, t, rng, st, scratch);
          const double T_b = transmittance(s, l, view.ray, t, view.t_out, rng, st, scratch);
          T_view = T_a * T_b;
          if (T_a > 0 && s.max_orders != 0) {
            densitiesAt(s, view.ray, t, rho);
            const double sig_s = sigmaSAt(s, rho, l);
            if (sig_s > 0)
              L += tracePath(s, l, view.ray.at(t), view.ray.d, false, rho, T_a * sig_s / q, rng,
                             st, ps);
          }
          if (view.hits_ground && T_view > 0 && s.max_orders != 0) {
            const Vec3 xg = s.rb * mc::normalize(view.ray.at(view.t_out));
            L += tracePath(s, l, xg, view.ray.d, true, rho, T_view * atm.ground_albedo[l], rng,
                           st, ps);
          }
        }
        { static const double dbg = getenv("PTDBG") ? atof(getenv("PTDBG")) : 0; if (dbg > 0 && L > dbg) std::fprintf(stderr, "BIG l=%zu i=%ld L=%g\n", l, i, L); }
        tally.add(l, L);
        tally.add(n_wl + l, view.hits_ground ? 0.0 : T_view);
      }
    }
    tally.s1[ch_violations] += static_cast<double>(st.violations);
    tally.s1[ch_tentative] += static_cast<double>(st.tentative);
  };
  long reported = 0;
  auto done = [&](const Tally& t) {
    if (options.progress && t.n - reported >= std::max(1L, options.samples / 20)) {
      reported = t.n;
      std::fprintf(stderr, "pathtrace: %ld samples, rel. error", t.n);
      for (size_t l = 0; l < n_wl; ++l)
        std::fprintf(stderr, " %.2e", t.mean(l) > 0 ? t.stdError(l) / t.mean(l) : 0.0);
      std::fprintf(stderr, "\n");
    }
    if (t.s1[ch_violations] > 0) return true;  // fail fast
    if (!(options.target_rel_error > 0) || t.n < 16384) return false;
    for (size_t l = 0; l < n_wl; ++l)
      if (t.mean(l) > 0 && t.stdError(l) > options.target_rel_error * t.mean(l)) return false;
    return true;
  };
  const Tally t = mc::runChunked(options.samples, 1024, threadCount(options.threads),
                                 2 * n_wl + 2, body, done, 16);
  RadianceEstimate e;
  e.paths = t.n;
  e.majorant_violations = static_cast<long>(t.s1[ch_violations]);
  e.tentative_collisions = static_cast<long>(t.s1[ch_tentative]);
  if (e.majorant_violations > 0)
    throw std::runtime_error("path tracer: " + std::to_string(e.majorant_violations) +
                             " majorant violations (density above its majorant at a tentative "
                             "collision): the estimate would be biased");
  for (size_t l = 0; l < n_wl; ++l) {
    e.radiance.push_back(t.mean(l));
    e.std_error.push_back(t.stdError(l));
    e.transmittance.push_back(t.mean(n_wl + l));
  }
  return e;
}

}  // namespace sky::ref
