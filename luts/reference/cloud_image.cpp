#include "cloud_image.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "mc_common.h"
#include "parallel.h"
#include "phase.h"
#include "scattering_orders.h"
#include "single_scattering.h"

namespace sky::ref {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vec3 fromAngles(double zenith, double azimuth) {
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

void checkOption(const char* field, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi)) {
    std::ostringstream s;
    s << field << " must be in [" << lo << ", " << hi << "] (got " << v << ")";
    throw std::invalid_argument(s.str());
  }
}

// Everything a pixel needs that does not change across the image.
struct RayContext {
  const Atmosphere& atm;
  const CloudField& field;
  PhaseFunction phase;
  Vec3 sun;
  const CloudImageOptions& opt;
  const Spectrum& ambient;
};

// E_sun T_atm(x -> sun) per wavelength; false (and zeros) where the planet hides the sun.
bool sunIrradiance(const RayContext& c, const Vec3& x, Spectrum& e) {
  const double R = c.atm.bottom_radius_m;
  const Vec3 xc{x.x, x.y, x.z + R};
  const double r = std::sqrt(xc.x * xc.x + xc.y * xc.y + xc.z * xc.z);
  const double mu_s = (xc.x * c.sun.x + xc.y * c.sun.y + xc.z * c.sun.z) / r;
  const Spectrum t = transmittanceToSpace(c.atm, r, mu_s);
  bool lit = false;
  for (size_t w = 0; w < e.size(); ++w) {
    e[w] = c.atm.solar_irradiance[w] * t[w];
    lit = lit || e[w] > 0;
  }
  return lit;
}

// The unit direction scattered from `w` by the phase function (cos theta from its exact sampler,
// azimuth uniform).
Vec3 scatterDirection(const RayContext& c, const Vec3& w, Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double cos_theta = samplePhaseCos(c.phase, u1, u2);
  return mc::rotateAbout(w, cos_theta, 2 * std::numbers::pi * u3);
}

// Full mode: the path from the first collision x (throughput beta, arriving along w), adding
// its contributions to `sum`. Returns the number of collisions.
std::int64_t tracePath(const RayContext& c, Vec3 x, Vec3 w, double beta, Rng& rng, TrackingStats& stats,
                       Spectrum& sum) {
  const double albedo = c.field.params().albedo;
  const size_t nw = sum.size();
  Spectrum e(nw, 0.0);
  std::int64_t collisions = 0;
  for (;;) {
    ++collisions;
    if (collisions > 100000000)  // not a cap on the estimate: a guard against a hang
      throw std::runtime_error("cloud path exceeded 1e8 scattering events (optical thickness too large)");
    // Next-event estimation of the sun: light arrives along -sun and leaves along -w, so the
    // scattering angle has cos = dot(w, sun).
    if (sunIrradiance(c, x, e)) {
      const double t_shadow = ratioTrackTransmittance(c.field, x, c.sun, rng, c.opt.tracking, stats);
      if (t_shadow > 0) {
        const double f = beta * albedo * evalPhase(c.phase, mc::dot(w, c.sun)) * t_shadow;
        for (size_t k = 0; k < nw; ++k) sum[k] += f * e[k];
      }
    }
    beta *= albedo;  // survival weighting: absorption is carried by the weight
    if (!mc::russianRoulette(beta, c.opt.rr_throughput, rng)) return collisions;
    w = scatterDirection(c, w, rng);
    const FreeFlight ff = deltaTrack(c.field, x, w, rng, c.opt.tracking, stats);
    if (!ff.collided) {
      // Escaped the shell for good: the sky above when the ray does not end on the ground.
      if (!c.ambient.empty() && !hitsGround(c.field, x, w))
        for (size_t k = 0; k < nw; ++k) sum[k] += beta * c.ambient[k];
      return collisions;
    }
    x = ff.position;
  }
}

}  // namespace

Vec3 cloudSunDirection(const CloudSun& sun) { return fromAngles(sun.zenith_deg * kDeg, sun.azimuth_deg * kDeg); }

Vec3 cloudPixelDirection(const CloudCamera& cam, const CloudSun& sun, int i, int j) {
  const double W = cam.width, H = cam.height;
  if (cam.projection == Projection::Equirect) {
    const double phi = sun.azimuth_deg * kDeg + 2 * std::numbers::pi * (i + 0.5) / W;
    const double theta = std::numbers::pi * (j + 0.5) / H;
    return fromAngles(theta, phi);
  }
  const double heading = cam.heading_deg * kDeg;
  const Vec3 forward = fromAngles((90.0 - cam.pitch_deg) * kDeg, heading);
  const Vec3 right{std::sin(heading), -std::cos(heading), 0.0};
  const Vec3 up = mc::cross(right, forward);
  const double tan_half = std::tan(0.5 * cam.fov_deg * kDeg);
  const double x = (2 * (i + 0.5) / W - 1) * tan_half * (W / H);
  const double y = (1 - 2 * (j + 0.5) / H) * tan_half;
  return mc::normalize({forward.x + x * right.x + y * up.x, forward.y + x * right.y + y * up.y,
                        forward.z + x * right.z + y * up.z});
}

Spectrum cloudAmbientRadiance(const Atmosphere& atm, const CloudParams& params, double sun_zenith_deg, int threads) {
  // A coarser grid than the solver's default: one irradiance at one sun angle needs far less
  // than the full LUT range. Measured for earth at h = 2750 m, sun zenith 60: 6 s instead of
  // 200 s, E_up within 0.07% / 0.12% / 0.16% (680 / 550 / 440 nm) of the default grid.
  OrdersOptions o;
  o.threads = threads;
  o.grid.n_r = 16;
  o.grid.n_mu_s = 16;
  o.grid.n_mu_half = 12;
  o.grid.n_phi = 13;
  // A day sky: most mu_s nodes above the horizon, the mu nodes as before the twilight defaults.
  o.grid.twilight_node_share = 0.3;
  o.grid.mu_distance_share = 0.5;
  o.table_r = 64;
  o.table_x = 128;
  o.table_sun_u = 256;
  const ScatteringOrdersSolver solver(atm, o);
  const SkyIrradiance e = solver.irradiance(0.5 * (params.bottom_m + params.top_m), sun_zenith_deg * kDeg);
  Spectrum l(e.diffuse.size());
  for (size_t k = 0; k < l.size(); ++k) l[k] = e.diffuse[k] / std::numbers::pi;
  return l;
}

namespace {

// Mode single: the midpoint rule in the collision CDF. Sub-step k of the view table carries the
// weight w_k = e^-tau_k - e^-tau_k+1 (exact given the quadrature's tau; sum = 1 - T_c) and F is
// taken at its CDF median tau_k* = -ln((e^-tau_k + e^-tau_k+1) / 2):
//   Q = albedo sum_k w_k F(x(tau_k*)),  F = p(theta) E_sun T_atm(x) e^-tau_sun(x),
// tau_sun by the sun-ray quadrature with sub-steps of sun_step_m.
Spectrum singleScatteringQuadrature(const RayContext& c, const Vec3& origin, const Vec3& direction,
                                    const OpticalDepthTable& table, double sun_step_m, TrackingStats& stats) {
  const size_t nw = c.atm.wavelengths_nm.size();
  const double albedo = c.field.params().albedo;
  const double phase = evalPhase(c.phase, mc::dot(direction, c.sun));
  Spectrum e(nw, 0.0), q(nw, 0.0);
  for (size_t k = 0; k + 1 < table.t.size(); ++k) {
    const double tau0 = table.tau[k], tau1 = table.tau[k + 1];
    if (!(tau1 > tau0)) continue;  // empty gap between majorant segments
    const double e0 = std::exp(-tau0), e1 = std::exp(-tau1), w = e0 - e1;
    const double t = table.distanceAt(-std::log(e0 - 0.5 * w));
    const Vec3 p{origin.x + t * direction.x, origin.y + t * direction.y, origin.z + t * direction.z};
    if (!sunIrradiance(c, p, e)) continue;
    const double tau_sun = opticalDepthToInfinity(c.field, p, c.sun, sun_step_m, c.opt.tau_stop_sun, c.opt.tracking, stats);
    if (tau_sun > c.opt.tau_stop_sun) continue;
    const double f = albedo * w * phase * std::exp(-tau_sun);
    for (size_t l = 0; l < nw; ++l) q[l] += f * e[l];
  }
  return q;
}

// Mode full: spp paths, the first collision from stratum k of the view ray's collision CDF.
void pathTraceRay(const RayContext& c, const Vec3& origin, const Vec3& direction, const OpticalDepthTable& table,
                  double weight, Rng& rng, TrackingStats& stats, std::int64_t& events, CloudPixel& px) {
  const size_t nw = px.radiance.size();
  const int n = c.opt.spp;
  Spectrum sum(nw, 0.0), sum2(nw, 0.0), x(nw, 0.0);
  for (int k = 0; k < n; ++k) {
    const double u = (k + rng.uniform()) / n;
    const double t = table.distanceAt(-std::log1p(-u * weight));
    const Vec3 p{origin.x + t * direction.x, origin.y + t * direction.y, origin.z + t * direction.z};
    std::fill(x.begin(), x.end(), 0.0);
    events += tracePath(c, p, direction, weight, rng, stats, x);
    for (size_t l = 0; l < nw; ++l) {
      sum[l] += x[l];
      sum2[l] += x[l] * x[l];
    }
  }
  for (size_t l = 0; l < nw; ++l) {
    const double mean = sum[l] / n;
    px.radiance[l] = mean;
    px.radiance_se[l] = std::sqrt(std::max(0.0, sum2[l] / n - mean * mean) / (n - 1));
  }
}

}  // namespace

CloudPixel renderCloudRay(const Atmosphere& atm, const CloudField& field, const Vec3& origin, const Vec3& direction,
                          const Vec3& sun_direction, const CloudImageOptions& opt, const Spectrum& ambient,
                          std::uint64_t stream, TrackingStats& stats, std::int64_t& scattering_events) {
  const RayContext c{atm, field, cloudPhaseFunction(field.params()), sun_direction, opt, ambient};
  const size_t nw = atm.wavelengths_nm.size();
  CloudPixel px;
  px.radiance.assign(nw, 0.0);
  px.radiance_se.assign(nw, 0.0);
  const OpticalDepthTable table =
      opticalDepthTable(field, origin, direction, opt.step_m, opt.tau_stop_view, opt.tracking, stats);
  // A ray stopped at tau_stop_view is dark: T_c = 0 (the truth is below e^-tau_stop_view).
  auto transmittance = [](const OpticalDepthTable& tb) { return tb.truncated ? 0.0 : std::exp(-tb.total()); };
  px.transmittance = transmittance(table);
  if (opt.mode == CloudImageMode::Single) {
    // Step halving: the whole computation again with both steps doubled (a quarter of the cost
    // more); every part of it (view tau, the CDF midpoint rule, sun tau) is second order in the
    // step where the integrands have kinks (texel boundaries, saturate), so |Q_h - Q_2h| / 3
    // estimates the error of Q_h.
    const OpticalDepthTable coarse_table =
        opticalDepthTable(field, origin, direction, 2 * opt.step_m, opt.tau_stop_view, opt.tracking, stats);
    px.transmittance_se = std::abs(px.transmittance - transmittance(coarse_table)) / 3;
    px.radiance = singleScatteringQuadrature(c, origin, direction, table, opt.sun_step_m, stats);
    const Spectrum coarse = singleScatteringQuadrature(c, origin, direction, coarse_table, 2 * opt.sun_step_m, stats);
    for (size_t l = 0; l < nw; ++l) px.radiance_se[l] = std::abs(px.radiance[l] - coarse[l]) / 3;
    return px;
  }
  const double weight = -std::expm1(-table.total());  // 1 - T_c: the probability of a collision
  if (!(weight > 0)) return px;
  Rng rng(opt.seed, stream);
  pathTraceRay(c, origin, direction, table, weight, rng, stats, scattering_events, px);
  return px;
}

CloudImage renderCloudImage(const Atmosphere& atm, const CloudField& field, const CloudCamera& cam, const CloudSun& sun,
                            const CloudImageOptions& opt) {
  checkOption("width", cam.width, 1, 8192);
  checkOption("height", cam.height, 1, 8192);
  validateCamera(cam);
  validateSun(sun);
  checkOption("spp", opt.spp, 2, 1e7);
  checkOption("step_m", opt.step_m, 1e-3, 1e4);
  checkOption("sun_step_m", opt.sun_step_m, 1e-3, 1e4);
  checkOption("tau_stop_view", opt.tau_stop_view, 1, 700);
  checkOption("tau_stop_sun", opt.tau_stop_sun, 1, 700);
  checkOption("tracking.max_piece_m", opt.tracking.max_piece_m, 1, 1e6);
  checkOption("tracking.rr_transmittance", opt.tracking.rr_transmittance, 1e-6, 1);
  checkOption("rr_throughput", opt.rr_throughput, 1e-6, 1);
  const double rg = field.params().planet_radius_m;
  if (std::abs(rg - atm.bottom_radius_m) > 1e-9 * atm.bottom_radius_m)
    throw std::invalid_argument("CloudParams.planet_radius_m must equal the atmosphere's bottom radius");
  if (field.params().top_m > atm.top_radius_m - atm.bottom_radius_m)
    throw std::invalid_argument("clouds.top_m must be below the atmosphere's top");

  const auto start = std::chrono::steady_clock::now();
  CloudImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.wavelengths_nm = atm.wavelengths_nm;
  const size_t nw = atm.wavelengths_nm.size();
  if (opt.mode == CloudImageMode::Full && field.params().ambient)
    img.ambient_radiance = opt.ambient_radiance ? *opt.ambient_radiance
                                                : cloudAmbientRadiance(atm, field.params(), sun.zenith_deg, opt.threads);
  if (!img.ambient_radiance.empty() && img.ambient_radiance.size() != nw)
    throw std::invalid_argument("ambient_radiance needs one value per wavelength");
  const size_t pixels = static_cast<size_t>(cam.width) * static_cast<size_t>(cam.height);
  img.radiance.assign(pixels * nw, 0.0);
  img.radiance_se.assign(pixels * nw, 0.0);
  img.transmittance.assign(pixels, 1.0);
  img.transmittance_se.assign(pixels, 0.0);
  std::vector<TrackingStats> stats(pixels);
  std::vector<std::int64_t> events(pixels, 0);
  const Vec3 origin{0, 0, cam.altitude_m};
  const Vec3 s = cloudSunDirection(sun);
  std::atomic<size_t> done{0};
  parallelFor(pixels, opt.threads, [&](size_t p) {
    const int i = static_cast<int>(p % static_cast<size_t>(cam.width));
    const int j = static_cast<int>(p / static_cast<size_t>(cam.width));
    const Vec3 d = cloudPixelDirection(cam, sun, i, j);
    // Stream per pixel: the image depends on the seed only, not on the thread schedule.
    const CloudPixel px = renderCloudRay(atm, field, origin, d, s, opt, img.ambient_radiance, p, stats[p], events[p]);
    for (size_t w = 0; w < nw; ++w) {
      img.radiance[p * nw + w] = px.radiance[w];
      img.radiance_se[p * nw + w] = px.radiance_se[w];
    }
    img.transmittance[p] = px.transmittance;
    img.transmittance_se[p] = px.transmittance_se;
    const size_t k = ++done;
    if (opt.progress && k % std::max<size_t>(1, pixels / 10) == 0)
      std::fprintf(stderr, "[cloud image] %zu / %zu pixels\n", k, pixels);
  });
  for (size_t p = 0; p < pixels; ++p) {
    img.stats.merge(stats[p]);
    img.scattering_events += events[p];
  }
  img.paths = opt.mode == CloudImageMode::Full ? static_cast<std::int64_t>(pixels) * opt.spp : 0;
  img.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (img.stats.violations > 0) {
    std::ostringstream m;
    m << "cloud majorant violated at " << img.stats.violations << " of " << img.stats.density_evaluations
      << " density evaluations (worst sigma_t / sigma_maj = " << img.stats.worst_violation_ratio
      << "): the estimate would be biased";
    throw std::runtime_error(m.str());
  }
  return img;
}

}  // namespace sky::ref
