#include "photon_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "mc_common.h"
#include "parallel.h"
#include "sphere_bvh.h"

namespace sky::ref::strategy {

namespace {

struct Photon {
  Vec3 x;
  Vec3 w;        // propagation direction at the collision
  double power;  // before the collision's albedo
};

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Start point, direction and power of photon `u1, u2` (uniform numbers).
void emit(const PhotonEmitter& em, const Sun& sun, long n, double u1, double u2, Ray& ray, double& power) {
  const Vec3 s = sun.to_sun;
  ray.d = {-s.x, -s.y, -s.z};
  if (em.kind == PhotonEmitter::Kind::Periodic) {
    ray.o = {u1 * em.period, u2 * em.period, em.z_top};
    // Irradiance on the horizontal plane E mu0 over the area W^2.
    power = sun.irradiance * std::max(s.z, 0.0) * em.period * em.period / static_cast<double>(n);
    return;
  }
  Vec3 t, b;
  mc::basis(s, t, b);
  double rho = 0, inv_pdf = 0;
  if (em.kind == PhotonEmitter::Kind::Disc) {
    rho = em.radius * std::sqrt(u1);
    inv_pdf = std::numbers::pi * em.radius * em.radius;
  } else {
    // p(s) = (1 + s^2/D^2)^(-3/2) / (2 pi D^2 c), c = 1 - (1 + R^2/D^2)^(-1/2); inverse CDF.
    const double D = em.focus_m, R = em.radius;
    const double c = -std::expm1(-0.5 * std::log1p(R * R / (D * D)));
    const double a = 1 - u1 * c;
    rho = D * std::sqrt(std::max(0.0, 1 / (a * a) - 1));
    const double q = 1 + rho * rho / (D * D);
    inv_pdf = 2 * std::numbers::pi * D * D * c * q * std::sqrt(q);
  }
  const double phi = 2 * std::numbers::pi * u2;
  const double ct = rho * std::cos(phi), cb = rho * std::sin(phi);
  ray.o = {em.centre.x + em.distance * s.x + ct * t.x + cb * b.x, em.centre.y + em.distance * s.y + ct * t.y + cb * b.y,
           em.centre.z + em.distance * s.z + ct * t.z + cb * b.z};
  power = sun.irradiance * inv_pdf / static_cast<double>(n);
}

template <class Store>
void tracePhoton(const Medium& m, const FreeFlightSampler& flight, Ray ray, double power, double rr, Rng& rng,
                 TrackStats& st, Store&& store) {
  const double threshold = rr * power;
  for (;;) {
    WalkVertex v;
    if (!nextWalkVertex(m, flight, ray, power, rng, st, v)) return;
    store(Photon{v.x, ray.d, power}, v.surface);
    power *= v.survival;
    if (!mc::russianRoulette(power, threshold, rng)) return;
    ray = {v.x, sampleWalkDirection(m, v, ray.d, rng)};
  }
}

// The copies of a photon in the base cell [0, W)^2: wrapped, plus ghosts across the edges it is
// within r of (so a query near an edge sees the photons beyond it).
template <class F>
void periodicCopies(Photon p, double W, double r, F&& f) {
  p.x.x -= W * std::floor(p.x.x / W);
  p.x.y -= W * std::floor(p.x.y / W);
  const int sx = p.x.x < r ? 1 : (p.x.x > W - r ? -1 : 0);
  const int sy = p.x.y < r ? 1 : (p.x.y > W - r ? -1 : 0);
  for (int gx = 0; gx <= (sx != 0 ? 1 : 0); ++gx)
    for (int gy = 0; gy <= (sy != 0 ? 1 : 0); ++gy) {
      Photon g = p;
      g.x.x += gx * sx * W;
      g.x.y += gy * sy * W;
      f(g);
    }
}

// Squared distance from x to the segment o + t d, t in [a, b].
double segmentDistance2(const Vec3& x, const Vec3& o, const Vec3& d, double a, double b) {
  const Vec3 v{x.x - o.x, x.y - o.y, x.z - o.z};
  const double t = std::clamp(v.x * d.x + v.y * d.y + v.z * d.z, a, b);
  const double dx = v.x - t * d.x, dy = v.y - t * d.y, dz = v.z - t * d.z;
  return dx * dx + dy * dy + dz * dz;
}

struct OpticalDepthTable {
  double t0 = 0, t1 = 0;
  std::vector<double> tau;
  double transmittance(double t) const {
    if (tau.size() < 2) return 1;
    const double u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) * static_cast<double>(tau.size() - 1);
    const size_t k = std::min(static_cast<size_t>(u), tau.size() - 2);
    const double f = u - static_cast<double>(k);
    return std::exp(-(tau[k] + f * (tau[k + 1] - tau[k])));
  }
};

double kernel2d(double d2, double r) {
  const double r2 = r * r;
  return d2 < r2 ? 2 / (std::numbers::pi * r2) * (1 - d2 / r2) : 0.0;
}

// One photon map of n photons at radius r: its estimate of the camera radiance.
double onePass(const RenderProblem& pb, const PhotonEmitter& em, const FreeFlightSampler& flight,
               const PhotonMapOptions& o, const OpticalDepthTable& table, const RayExtent& cam_extent, int pass,
               double r, TrackStats& stats, size_t& stored, size_t& memory) {
  const Medium& m = *pb.medium;
  const long n = o.photons_per_pass;
  const bool periodic = em.kind == PhotonEmitter::Kind::Periodic;
  const Ray& cam = pb.camera;
  // The pieces of the camera ray the gather visits: (shift, ta, tb); one unshifted piece unless
  // periodic, where the ray is cut at x = k W, y = l W and each piece moved onto the base cell.
  struct Piece {
    Vec3 shift;
    double ta, tb;
  };
  std::vector<Piece> pieces;
  if (!cam_extent.empty && cam_extent.t_out > cam_extent.t_in) {
    if (!periodic) {
      pieces.push_back({{0, 0, 0}, cam_extent.t_in, cam_extent.t_out});
    } else {
      const double W = em.period;
      std::vector<double> cuts{cam_extent.t_in, cam_extent.t_out};
      for (int a = 0; a < 2; ++a) {
        const double oa = a == 0 ? cam.o.x : cam.o.y, da = a == 0 ? cam.d.x : cam.d.y;
        if (da == 0) continue;
        const double x0 = oa + cam_extent.t_in * da, x1 = oa + cam_extent.t_out * da;
        for (double k = std::ceil(std::min(x0, x1) / W); k * W <= std::max(x0, x1); ++k) {
          const double t = (k * W - oa) / da;
          if (t > cam_extent.t_in && t < cam_extent.t_out) cuts.push_back(t);
        }
      }
      std::sort(cuts.begin(), cuts.end());
      for (size_t k = 0; k + 1 < cuts.size(); ++k) {
        if (!(cuts[k + 1] > cuts[k])) continue;
        const Vec3 mid = cam.at(0.5 * (cuts[k] + cuts[k + 1]));
        pieces.push_back({{W * std::floor(mid.x / W), W * std::floor(mid.y / W), 0}, cuts[k], cuts[k + 1]});
      }
    }
  }
  const bool ground_query = cam_extent.hits_surface && m.surfaceAlbedo() > 0;
  const Vec3 xg = ground_query ? m.onSurface(cam.at(cam_extent.t_out)) : Vec3{};
  // A full map keeps every photon; this one query can only use those within r of the camera
  // ray (or of its ground point): only they are kept, the memory of the full map is reported.
  auto near = [&](const Photon& p, bool surface) {
    if (surface) {
      if (!ground_query) return false;
      const double dx = p.x.x - xg.x, dy = p.x.y - xg.y, dz = p.x.z - xg.z;
      return dx * dx + dy * dy + dz * dz <= r * r;
    }
    for (const Piece& q : pieces) {
      const Vec3 origin{cam.o.x - q.shift.x, cam.o.y - q.shift.y, cam.o.z - q.shift.z};
      if (segmentDistance2(p.x, origin, cam.d, q.ta, q.tb) <= r * r) return true;
    }
    return false;
  };
  const long chunk = std::clamp(n / 64, 256L, 65536L);
  const size_t chunks = static_cast<size_t>((n + chunk - 1) / chunk);
  std::vector<std::vector<Photon>> vol(chunks), surf(chunks);
  std::vector<TrackStats> st(chunks);
  std::vector<size_t> all(chunks, 0);
  parallelFor(chunks, o.threads, [&](size_t c) {
    auto store = [&](const Photon& p, bool surface) {
      auto keep = [&](const Photon& q) {
        ++all[c];
        if (near(q, surface)) (surface ? surf[c] : vol[c]).push_back(q);
      };
      if (periodic) periodicCopies(p, em.period, r, keep);
      else keep(p);
    };
    for (long i = static_cast<long>(c) * chunk; i < std::min(n, static_cast<long>(c + 1) * chunk); ++i) {
      Rng rng(o.seed, static_cast<std::uint64_t>(pass) * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(i));
      Ray ray;
      double power = 0;
      const double u1 = rng.uniform();
      emit(em, pb.sun, n, u1, rng.uniform(), ray, power);
      tracePhoton(m, flight, ray, power, o.rr_threshold, rng, st[c], store);
    }
  });
  std::vector<Photon> volume, surface;
  size_t total = 0;
  for (size_t c = 0; c < chunks; ++c) {
    volume.insert(volume.end(), vol[c].begin(), vol[c].end());
    surface.insert(surface.end(), surf[c].begin(), surf[c].end());
    stats.merge(st[c]);
    total += all[c];
  }
  auto buildBvh = [&](const std::vector<Photon>& ph, SphereBvh& bvh) {
    std::vector<Vec3> c(ph.size());
    std::vector<double> radii(ph.size(), r);
    for (size_t i = 0; i < ph.size(); ++i) c[i] = ph[i].x;
    bvh.build(c, radii, {}, 4);
  };
  SphereBvh vbvh, sbvh;
  buildBvh(volume, vbvh);
  buildBvh(surface, sbvh);
  stored = total;
  // Per photon: the record and its share of a BVH with 4 photons per leaf (a node per 2).
  const double per_photon = static_cast<double>(sizeof(Photon) + sizeof(std::uint32_t)) +
                            0.5 * static_cast<double>(sizeof(SphereBvh::Node));
  memory = static_cast<size_t>(per_photon * static_cast<double>(total));
  if (cam_extent.empty) return 0;
  const Vec3 back{-cam.d.x, -cam.d.y, -cam.d.z};
  double L = 0;
  for (const Piece& q : pieces) {
    const Ray ray{{cam.o.x - q.shift.x, cam.o.y - q.shift.y, cam.o.z - q.shift.z}, cam.d};
    vbvh.forEachCrossed(ray, q.ta, q.tb, [&](std::uint32_t i, double, double, double d2) {
      const Photon& p = volume[i];
      const double t = dot({p.x.x - ray.o.x, p.x.y - ray.o.y, p.x.z - ray.o.z}, ray.d);
      if (t < q.ta || t > q.tb) return;
      const double sig_t = m.sigmaT(p.x);
      if (!(sig_t > 0)) return;
      L += kernel2d(d2, r) * table.transmittance(t) * m.sigmaS(p.x) / sig_t * m.phase(p.x, dot(p.w, back)) * p.power;
    });
  }
  if (ground_query && !surface.empty()) {
    double E = 0;
    sbvh.forEachContaining(xg, [&](std::uint32_t i) {
      const Photon& p = surface[i];
      const double dx = p.x.x - xg.x, dy = p.x.y - xg.y, dz = p.x.z - xg.z;
      E += kernel2d(dx * dx + dy * dy + dz * dz, r) * p.power;
    });
    L += table.transmittance(cam_extent.t_out) * m.surfaceAlbedo() * std::numbers::inv_pi * E;
  }
  return L;
}

}  // namespace

PhotonMapEstimate photonMapRadiance(const RenderProblem& pb, const PhotonEmitter& em, const FreeFlightSampler& flight,
                                    const PhotonMapOptions& o) {
  if (!pb.medium) throw std::invalid_argument("photon map: no medium");
  if (o.photons_per_pass < 1) throw std::invalid_argument("photon map: photons_per_pass must be >= 1");
  if (o.passes < 2) throw std::invalid_argument("photon map: passes must be >= 2 (the standard error needs two)");
  if (!(o.radius_m > 0)) throw std::invalid_argument("photon map: radius_m must be > 0");
  if (!(o.alpha > 0 && o.alpha < 1)) throw std::invalid_argument("photon map: alpha must be in (0, 1)");
  if (em.kind == PhotonEmitter::Kind::Periodic && !(em.period > 2 * o.radius_m))
    throw std::invalid_argument("photon map: the period must exceed twice the radius");
  if (em.kind != PhotonEmitter::Kind::Periodic && !(em.radius > 0 && em.distance > 0))
    throw std::invalid_argument("photon map: the emitter needs a radius and a distance > 0");
  if (em.kind == PhotonEmitter::Kind::Focused && !(em.focus_m > 0))
    throw std::invalid_argument("photon map: focus_m must be > 0");
  if (pb.max_orders != -1) throw std::invalid_argument("photon map: it gathers all orders (max_orders must be -1)");
  const Medium& m = *pb.medium;
  const double cpu0 = processCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  PhotonMapEstimate out;
  // The camera ray's optical-depth table (exact quadrature between 512 nodes).
  const RayExtent ce = m.extent(pb.camera);
  OpticalDepthTable table;
  if (!ce.empty && ce.t_out > ce.t_in) {
    table.t0 = ce.t_in;
    table.t1 = ce.t_out;
    table.tau.assign(513, 0.0);
    TrackStats st;
    for (size_t k = 1; k < table.tau.size(); ++k) {
      const double a = ce.t_in + (ce.t_out - ce.t_in) * static_cast<double>(k - 1) / 512;
      const double b = ce.t_in + (ce.t_out - ce.t_in) * static_cast<double>(k) / 512;
      table.tau[k] = table.tau[k - 1] + opticalDepth(m, pb.camera, a, b, st);
    }
  }
  double s1 = 0, s2 = 0, r2 = o.radius_m * o.radius_m;
  int done = 0;
  for (int p = 0; p < o.passes; ++p) {
    const double r = std::sqrt(r2);
    size_t stored = 0, memory = 0;
    const double L = onePass(pb, em, flight, o, table, ce, p, r, out.estimate.stats, stored, memory);
    s1 += L;
    s2 += L * L;
    ++done;
    out.final_radius_m = r;
    out.stored_photons = stored;
    out.memory_bytes = std::max(out.memory_bytes, memory);
    if (o.progressive) r2 *= (static_cast<double>(p + 1) + o.alpha) / static_cast<double>(p + 2);
    if (out.estimate.stats.violations > 0) break;
    if (o.max_seconds > 0 && done >= 2 && processCpuSeconds() - cpu0 > o.max_seconds) {
      out.estimate.stopped_early = done < o.passes;
      break;
    }
  }
  if (out.estimate.stats.violations > 0)
    throw std::runtime_error("photon map: " + std::to_string(out.estimate.stats.violations) +
                             " majorant violations while tracing photons: the map would be biased");
  const double mean = s1 / done;
  out.passes = done;
  out.estimate.value = mean;
  out.estimate.std_error = std::sqrt(std::max(0.0, s2 / done - mean * mean) / (done - 1));
  out.estimate.samples = static_cast<long>(done) * o.photons_per_pass;
  out.estimate.cpu_seconds = processCpuSeconds() - cpu0;
  out.estimate.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace sky::ref::strategy
