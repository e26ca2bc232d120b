#include "strategy_path_tracer.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "gauss_legendre.h"
#include "mc_common.h"
#include "parallel.h"

namespace sky::ref::strategy {

namespace {

using mc::Tally;

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

void throwOnViolations(const TrackStats& st, const std::string& what) {
  if (st.violations == 0) return;
  std::ostringstream m;
  m << what << ": " << st.violations << " majorant violations (sigma_t outside [sigma_lo, sigma_hi] at a tracked "
    << "event, worst sigma_t / sigma_hi = " << st.worst_ratio << "): the estimate would be biased";
  throw std::runtime_error(m.str());
}

// T from x towards the sun: 0 if the ground is in the way, 1 outside the medium.
double sunTransmittance(const Medium& m, const Sun& sun, const Vec3& x, const TransmittanceEstimator& est, Rng& rng,
                        TrackStats& st) {
  const Ray r{x, sun.to_sun};
  const RayExtent e = m.extent(r);
  if (e.hits_surface) return 0;
  if (e.empty || !(e.t_out > e.t_in)) return 1;
  return est.estimate(m, r, e.t_in, e.t_out, rng, st);
}

}  // namespace

bool nextWalkVertex(const Medium& m, const FreeFlightSampler& flight, const Ray& ray, double& w, Rng& rng,
                    TrackStats& st, WalkVertex& v) {
  const RayExtent e = m.extent(ray);
  if (e.empty) return false;
  Flight f;
  if (e.t_out > e.t_in) f = flight.sample(m, ray, e.t_in, e.t_out, rng, st);
  w *= f.weight;
  if (!(w > 0)) return false;
  if (f.collided) {
    v.x = ray.at(f.t);
    v.surface = false;
    const double sig_t = m.sigmaT(v.x);
    v.survival = sig_t > 0 ? m.sigmaS(v.x) / sig_t : 0.0;
    return true;
  }
  if (e.hits_surface && m.surfaceAlbedo() > 0) {
    v.x = m.onSurface(ray.at(e.t_out));
    v.surface = true;
    v.survival = m.surfaceAlbedo();
    return true;
  }
  return false;  // escaped (or absorbed by a black ground)
}

Vec3 sampleWalkDirection(const Medium& m, const WalkVertex& v, const Vec3& d_in, Rng& rng) {
  if (v.surface) {
    const double u1 = rng.uniform();
    return mc::sampleCosineHemisphere(m.surfaceNormal(v.x), u1, rng.uniform());
  }
  const double c = m.samplePhaseCos(v.x, rng);
  return mc::rotateAbout(d_in, c, 2 * std::numbers::pi * rng.uniform());
}

namespace {

double tracePath(const RenderProblem& pb, const FreeFlightSampler& flight, const TransmittanceEstimator& shadow,
                 double rr, Rng& rng, TrackStats& st) {
  const Medium& m = *pb.medium;
  const double E = pb.sun.irradiance;
  Ray ray = pb.camera;
  double w = 1, L = 0;
  for (int order = 1;; ++order) {
    WalkVertex v;
    if (!nextWalkVertex(m, flight, ray, w, rng, st, v)) break;
    w *= v.survival;
    if (!(w > 0)) break;
    if (v.surface) {
      const double c = dot(m.surfaceNormal(v.x), pb.sun.to_sun);
      if (c > 0) L += w * E * c * std::numbers::inv_pi * sunTransmittance(m, pb.sun, v.x, shadow, rng, st);
    } else {
      const double p = m.phase(v.x, dot(pb.sun.to_sun, ray.d));
      if (p > 0) L += w * E * p * sunTransmittance(m, pb.sun, v.x, shadow, rng, st);
    }
    if (pb.max_orders >= 0 && order >= pb.max_orders) break;
    if (!mc::russianRoulette(w, rr, rng)) break;
    ray = {v.x, sampleWalkDirection(m, v, ray.d, rng)};
  }
  return L;
}

template <class Sample>
Estimate runSamples(const RunOptions& o, const std::string& what, Sample&& sample) {
  if (o.samples < 2) throw std::invalid_argument(what + ": samples must be >= 2");
  if (!(o.max_seconds >= 0)) throw std::invalid_argument(what + ": max_seconds must be >= 0");
  Estimate est;
  std::mutex mutex;
  const double cpu0 = processCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  const long chunk = std::clamp(o.samples / 256, 16L, 4096L);
  auto body = [&](long first, long last, Tally& tally) {
    TrackStats st;
    for (long i = first; i < last; ++i) {
      Rng rng(o.seed, static_cast<std::uint64_t>(i));
      tally.add(0, sample(rng, st));
    }
    std::lock_guard<std::mutex> lock(mutex);
    est.stats.merge(st);
  };
  auto done = [&](const Tally&) {
    if (est.stats.violations > 0) return true;  // fail fast
    if (o.max_seconds > 0 && processCpuSeconds() - cpu0 > o.max_seconds) {
      est.stopped_early = true;
      return true;
    }
    return false;
  };
  const Tally t = mc::runChunked(o.samples, chunk, resolveThreads(o.threads), 1, body, done, 8);
  est.cpu_seconds = processCpuSeconds() - cpu0;
  est.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  est.samples = t.n;
  est.value = t.mean(0);
  est.std_error = t.stdError(0);
  if (est.samples >= o.samples) est.stopped_early = false;
  throwOnViolations(est.stats, what);
  return est;
}

}  // namespace

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Estimate pathTrace(const RenderProblem& pb, const FreeFlightSampler& flight, const TransmittanceEstimator& shadow,
                   const RunOptions& o) {
  if (!pb.medium) throw std::invalid_argument("pathTrace: no medium");
  return runSamples(o, "path tracer (" + flight.name() + " / " + shadow.name() + ")", [&](Rng& rng, TrackStats& st) {
    return tracePath(pb, flight, shadow, o.rr_threshold, rng, st);
  });
}

Estimate transmittanceAlongCamera(const RenderProblem& pb, const TransmittanceEstimator& est, const RunOptions& o) {
  const Medium& m = *pb.medium;
  const RayExtent e = m.extent(pb.camera);
  return runSamples(o, "transmittance (" + est.name() + ")", [&](Rng& rng, TrackStats& st) {
    if (e.empty) return 1.0;
    if (e.hits_surface) return 0.0;
    return e.t_out > e.t_in ? est.estimate(m, pb.camera, e.t_in, e.t_out, rng, st) : 1.0;
  });
}

QuadratureEstimate singleScatteringQuadrature(const RenderProblem& pb, int refine, int threads) {
  if (refine < 0 || refine > 8) throw std::invalid_argument("singleScatteringQuadrature: refine must be in [0, 8]");
  const Medium& m = *pb.medium;
  const double cpu0 = processCpuSeconds();
  const QuadratureOptions q;
  const GaussLegendreRule gl = gaussLegendre(8);
  const Ray& cam = pb.camera;
  const RayExtent e = m.extent(cam);
  auto quadrature = [&](int level) {
    if (e.empty) return 0.0;
    std::vector<std::pair<double, double>> coarse, pieces;
    if (e.t_out > e.t_in) m.quadraturePieces(cam, e.t_in, e.t_out, coarse);
    const int split = 1 << level;
    for (const auto& [a, b] : coarse)
      for (int k = 0; k < split; ++k)
        pieces.emplace_back(a + (b - a) * k / split, k + 1 == split ? b : a + (b - a) * (k + 1) / split);
    // Nodes in order with their weights; the view optical depth accumulates node to node.
    std::vector<double> t, w;
    for (const auto& [a, b] : pieces)
      for (size_t i = 0; i < gl.x.size(); ++i) {
        t.push_back(0.5 * (a + b) + 0.5 * (b - a) * gl.x[i]);
        w.push_back(0.5 * (b - a) * gl.w[i]);
      }
    TrackStats st;
    std::vector<double> tau(t.size());
    double acc = 0, prev = e.t_in;
    size_t n = 0;
    for (; n < t.size() && acc <= q.tau_stop; ++n) {
      acc += opticalDepth(m, cam, prev, t[n], st, q);
      tau[n] = acc;
      prev = t[n];
    }
    std::vector<double> f(n, 0.0);
    parallelFor(n, threads, [&](size_t i) {
      TrackStats s;
      const Vec3 x = cam.at(t[i]);
      const double sig_s = m.sigmaS(x);
      if (!(sig_s > 0)) return;
      const Ray sr{x, pb.sun.to_sun};
      const RayExtent se = m.extent(sr);
      if (se.hits_surface) return;
      const double ts = se.empty ? 0.0 : opticalDepth(m, sr, se.t_in, se.t_out, s, q);
      if (ts > q.tau_stop) return;
      f[i] = std::exp(-tau[i] - ts) * sig_s * m.phase(x, dot(pb.sun.to_sun, cam.d)) * pb.sun.irradiance;
    });
    double L = 0;
    for (size_t i = 0; i < n; ++i) L += w[i] * f[i];
    if (e.hits_surface && m.surfaceAlbedo() > 0 && n == t.size()) {
      const Vec3 xg = m.onSurface(cam.at(e.t_out));
      const double c = dot(m.surfaceNormal(xg), pb.sun.to_sun);
      const double tv = opticalDepth(m, cam, e.t_in, e.t_out, st, q);
      const Ray sr{xg, pb.sun.to_sun};
      const RayExtent se = m.extent(sr);
      if (c > 0 && !se.hits_surface) {
        const double ts = se.empty ? 0.0 : opticalDepth(m, sr, se.t_in, se.t_out, st, q);
        L += std::exp(-tv - ts) * m.surfaceAlbedo() * std::numbers::inv_pi * c * pb.sun.irradiance;
      }
    }
    return L;
  };
  QuadratureEstimate r;
  const double coarse = quadrature(refine);
  r.value = quadrature(refine + 1);
  r.error = std::abs(r.value - coarse);
  r.cpu_seconds = processCpuSeconds() - cpu0;
  return r;
}

}  // namespace sky::ref::strategy
