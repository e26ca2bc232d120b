#include "strategy_storage.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "parallel.h"
#include "strategy_media.h"

namespace sky::ref::strategy {

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<StorageRow> compareStorage(const CloudSceneSpec& spec, const std::vector<double>& grid_texels_m,
                                       const std::vector<double>& point_spacings_m, long points, long rays,
                                       bool progress) {
  const Box box = cloudColumnBox(spec);
  const auto field = sharedCloudField(spec);
  // The procedural field as a medium; every representation is compared inside the box.
  const auto procedural = makeCloudMedium(field, 0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y), 2000);
  Rng rng(20261218, 0);
  std::vector<Vec3> pts(static_cast<size_t>(points));
  for (Vec3& p : pts)
    p = {box.lo.x + rng.uniform() * (box.hi.x - box.lo.x), box.lo.y + rng.uniform() * (box.hi.y - box.lo.y),
         box.lo.z + rng.uniform() * (box.hi.z - box.lo.z)};
  // Rays: a random point of the box, a uniform direction, clipped to the box.
  std::vector<Ray> ray_list;
  std::vector<std::pair<double, double>> spans;
  for (long k = 0; k < rays; ++k) {
    const Vec3 p{box.lo.x + rng.uniform() * (box.hi.x - box.lo.x), box.lo.y + rng.uniform() * (box.hi.y - box.lo.y),
                 box.lo.z + rng.uniform() * (box.hi.z - box.lo.z)};
    const double cz = 2 * rng.uniform() - 1, phi = 2 * std::numbers::pi * rng.uniform(), sz = std::sqrt(1 - cz * cz);
    const Ray line{p, {sz * std::cos(phi), sz * std::sin(phi), cz}};
    double a = -1e9, b = 1e9;
    box.clip(line, a, b);
    // From the box entry: the media take t >= 0 (the cloud's shell intervals start at the origin).
    ray_list.push_back({line.at(a), line.d});
    spans.emplace_back(0.0, b - a);
  }
  auto depths = [&](const Medium& m) {
    std::vector<double> tau(ray_list.size());
    parallelFor(ray_list.size(), spec.threads, [&](size_t i) {
      TrackStats st;
      tau[i] = opticalDepth(m, ray_list[i], spans[i].first, spans[i].second, st, {1e-7, 1e-9, 1e9});
    });
    return tau;
  };
  std::vector<double> ref_rho(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) ref_rho[i] = field->density(pts[i]);
  double mean_rho = 0;
  for (double v : ref_rho) mean_rho += v;
  mean_rho /= static_cast<double>(pts.size());
  const std::vector<double> ref_tau = depths(*procedural);
  double mean_tau = 0;
  for (double v : ref_tau) mean_tau += v;
  mean_tau /= static_cast<double>(ref_tau.size());
  const double sigma = field->params().extinction_per_m;

  std::vector<StorageRow> out;
  auto measure = [&](const std::string& rep, const std::string& param, const Medium& m, size_t memory, double build_s) {
    StorageRow r;
    r.representation = rep;
    r.parameter = param;
    r.memory_bytes = memory;
    r.build_seconds = build_s;
    r.points = points;
    r.rays = rays;
    const auto t0 = std::chrono::steady_clock::now();
    double sum2 = 0;
    std::vector<double> rho(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) rho[i] = m.sigmaT(pts[i]) / sigma;
    r.eval_ns = 1e9 * seconds(t0) / static_cast<double>(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      const double d = rho[i] - ref_rho[i];
      sum2 += d * d;
      r.rho_max_abs = std::max(r.rho_max_abs, std::abs(d));
    }
    r.rho_rms_rel = std::sqrt(sum2 / static_cast<double>(pts.size())) / mean_rho;
    const std::vector<double> tau = depths(m);
    double t2 = 0, T2 = 0;
    for (size_t i = 0; i < tau.size(); ++i) {
      t2 += (tau[i] - ref_tau[i]) * (tau[i] - ref_tau[i]);
      const double dT = std::exp(-tau[i]) - std::exp(-ref_tau[i]);
      T2 += dT * dT;
    }
    r.tau_rms_rel = std::sqrt(t2 / static_cast<double>(tau.size())) / mean_tau;
    r.transmittance_rms = std::sqrt(T2 / static_cast<double>(tau.size()));
    if (progress)
      std::fprintf(stderr, "[storage] %-10s %-22s %10zu B  %7.0f ns  rho rms %.3f%%  tau rms %.3f%%\n", rep.c_str(),
                   param.c_str(), memory, r.eval_ns, 100 * r.rho_rms_rel, 100 * r.tau_rms_rel);
    out.push_back(r);
  };
  measure("procedural", "noise volumes + weather", *procedural, procedural->memoryBytes(), 0);
  // A stored representation at one resolution: built (and timed) from the spec with that knob.
  auto measureStored = [&](const std::string& rep, double knob, const char* knob_unit, const char* elements_unit,
                           double CloudSceneSpec::*knob_field, StrategyScene (*build)(const CloudSceneSpec&)) {
    CloudSceneSpec s = spec;
    s.*knob_field = knob;
    const auto t0 = std::chrono::steady_clock::now();
    const StrategyScene scene = build(s);
    std::ostringstream p;
    p << knob << knob_unit << scene.elements << elements_unit;
    measure(rep, p.str(), *scene.problem.medium, scene.problem.medium->memoryBytes(), seconds(t0));
  };
  for (double texel : grid_texels_m)
    measureStored("grid", texel, " m, ", " texels", &CloudSceneSpec::grid_texel_m, makeCloudGridScene);
  for (double spacing : point_spacings_m)
    measureStored("points", spacing, " m lattice, ", " particles", &CloudSceneSpec::point_spacing_m,
                  makeCloudPointsScene);
  return out;
}

std::string storageCsvHeader() {
  return "representation,parameter,memory_bytes,build_s,eval_ns,rho_rms_rel,rho_max_abs,tau_rms_rel,transmittance_rms,"
         "points,rays";
}

std::string storageCsvLine(const StorageRow& r) {
  std::ostringstream s;
  s.precision(6);
  s << r.representation << ",\"" << r.parameter << "\"," << r.memory_bytes << ',' << r.build_seconds << ',' << r.eval_ns
    << ',' << r.rho_rms_rel << ',' << r.rho_max_abs << ',' << r.tau_rms_rel << ',' << r.transmittance_rms << ','
    << r.points << ',' << r.rays;
  return s.str();
}

}  // namespace sky::ref::strategy
