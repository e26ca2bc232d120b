#include "golden_reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "cloud_layer_error.h"
#include "cloud_reference_cache.h"
#include "cloud_reference_scenes.h"
#include "reference/cloud_scene.h"
#include "reference/single_scattering.h"
#include "reference_cache.h"
#include "reference_queries.h"

namespace sky::golden {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

nlohmann::json percentiles(std::vector<double> e, size_t pixels) {
  std::sort(e.begin(), e.end());
  const auto at = [&](double q) { return e.empty() ? 0.0 : e[std::min(e.size() - 1, static_cast<size_t>(q * static_cast<double>(e.size())))]; };
  return {{"metric", "relative error per pixel and channel (median, p95, max)"},
          {"median", at(0.5)}, {"p95", at(0.95)}, {"max", e.empty() ? 0.0 : e.back()},
          {"pixels", pixels}, {"values", e.size()}};
}

// The pixels the sky metrics sample: every kSkyStride-th column and row (a 32 x 18 lattice at
// 96 x 54; the reference answers a query in ~50 ms, the full image would take 5 minutes), the
// sun's disc (3 radii) left out.
constexpr int kSkyStride = 3;

struct SkyQueries {
  std::vector<test::ReferenceQuery> queries;
  std::vector<size_t> pixel_of;
};

SkyQueries skyQueries(const Scene& s) {
  const ref::Atmosphere atm = ref::atmosphereFromScene(s);
  const ref::CloudCamera cam = ref::cloudCameraFromScene(s);
  const ref::CloudSun sun = ref::cloudSunFromScene(s);
  const ref::Vec3 sd = ref::cloudSunDirection(sun);
  const double disc = 3.0 * atm.sun_angular_radius_rad;
  SkyQueries q;
  for (int j = kSkyStride / 2; j < s.height; j += kSkyStride) {
    for (int i = kSkyStride / 2; i < s.width; i += kSkyStride) {
      const ref::Vec3 d = ref::cloudPixelDirection(cam, sun, i, j);
      if (std::acos(std::clamp(d.x * sd.x + d.y * sd.y + d.z * sd.z, -1.0, 1.0)) < disc) continue;
      const double zenith = std::acos(std::clamp(d.z, -1.0, 1.0));
      double azimuth = std::atan2(d.y, d.x) - s.sun.azimuth_deg * kDeg;
      azimuth = std::remainder(azimuth, 2 * std::numbers::pi);
      q.queries.push_back({s.camera.altitude_m, s.sun.zenith_deg, zenith / kDeg, std::abs(azimuth) / kDeg});
      q.pixel_of.push_back(static_cast<size_t>(j) * s.width + i);
    }
  }
  return q;
}

std::string cacheName(const GoldenCase& c) { return "golden-" + c.name; }

nlohmann::json skyError(const GoldenCase& c, const Image& gpu, bool single_only) {
  const Scene& s = c.scene;
  const ref::Atmosphere atm = ref::atmosphereFromScene(s);
  const SkyQueries sq = skyQueries(s);
  const std::vector<test::ReferenceQuery>& queries = sq.queries;
  const std::vector<size_t>& pixel_of = sq.pixel_of;
  std::vector<std::vector<double>> ref;
  if (single_only) {
    for (const test::ReferenceQuery& q : queries) {
      ref.push_back(ref::singleScattering(atm, {q.altitude_m, q.sun_zenith_deg * kDeg, q.view_zenith_deg * kDeg,
                                                q.view_azimuth_deg * kDeg})
                        .radiance);
    }
  } else {
    ref = test::referenceRadiance(atm, queries, cacheName(c));
  }
  double max_ref = 0;
  for (const auto& r : ref) max_ref = std::max({max_ref, r[0], r[1], r[2]});
  std::vector<double> errors;
  for (size_t k = 0; k < queries.size(); ++k) {
    for (int ch = 0; ch < 3; ++ch) {
      const double r = ref[k][static_cast<size_t>(ch)];
      if (r < 1e-4 * max_ref) continue;
      errors.push_back(std::abs(gpu.pixels[pixel_of[k] * 3 + static_cast<size_t>(ch)] - r) / r);
    }
  }
  return percentiles(errors, queries.size());
}

nlohmann::json cloudError(const GoldenCase& c, const Image& layer, bool full) {
  // Single scattering at the GL gates' reference options (20 m view, 40 m sun sub-steps), all
  // orders by 64 paths per pixel at the default steps. The cache key hashes the scene's cloud
  // fields, so cases that differ only in the GPU's pass or quality share one image.
  ref::CloudImageOptions o = test::singleScatteringReferenceOptions();
  if (full) {
    o = ref::CloudImageOptions{};
    o.mode = ref::CloudImageMode::Full;
    o.spp = 64;
  }
  const ref::CloudImage ref = test::cloudReferenceImage(c.scene, o, full ? "golden-clouds-full" : "golden-clouds-single");
  const test::CloudLayerError e = test::cloudLayerError(layer, ref, c.scene);
  return {{"metric", std::string("relative RMSE of L_c where T_c <= 0.95 against the ") +
                         (full ? "all-orders path-traced" : "single-scattering") + " reference"},
          {"rmse", e.rmse_rel}, {"reference_noise", e.ref_noise_rel}, {"t_rmse", e.t_rmse},
          {"mean_signed", e.mean_signed}, {"cloudy_pixels", e.cloudy}};
}

}  // namespace

void prefillSkyReference(const std::vector<const GoldenCase*>& cases) {
  // Cases with the same atmosphere share one solver precompute (~4 minutes).
  std::vector<std::pair<ref::Atmosphere, std::vector<test::NamedQueries>>> groups;
  for (const GoldenCase* c : cases) {
    if (c->reference != "sky") continue;
    const ref::Atmosphere atm = ref::atmosphereFromScene(c->scene);
    const nlohmann::json key = ref::atmosphereToJson(atm);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& e) { return ref::atmosphereToJson(e.first) == key; });
    if (g == groups.end()) g = groups.insert(groups.end(), {atm, {}});
    g->second.push_back({cacheName(*c), skyQueries(c->scene).queries});
  }
  for (const auto& [atm, sets] : groups) test::fillReferenceCache(atm, sets);
}

nlohmann::json referenceError(const GoldenCase& c, const GoldenFrame& frame) {
  if (c.reference == "sky") return skyError(c, frame.radiance, false);
  if (c.reference == "sky_single") return skyError(c, frame.radiance, true);
  if (c.reference == "clouds_single") return cloudError(c, frame.cloud_layer, false);
  if (c.reference == "clouds_full") return cloudError(c, frame.cloud_layer, true);
  return {{"none", c.why_no_reference}};
}

}  // namespace sky::golden
