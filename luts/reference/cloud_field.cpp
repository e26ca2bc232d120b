#include "cloud_field.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace sky::ref {

using clouds::remap;
using clouds::saturate;

namespace {

void check(const char* field, double v, double lo, double hi) {
  if (!(std::isfinite(v) && v >= lo && v <= hi)) {
    std::ostringstream s;
    s << "clouds." << field << " must be in [" << lo << ", " << hi << "] (got " << v << ")";
    throw std::invalid_argument(s.str());
  }
}

// Section 5's height profile pieces: top(t) = 0.3 + 0.7 t, fall(t) = 0.1 + 0.3 t.
double profileTop(double t) { return 0.3 + 0.7 * t; }
double profileFall(double t) { return 0.1 + 0.3 * t; }

double floorDiv(std::int64_t a, std::int64_t b) { return std::floor(static_cast<double>(a) / static_cast<double>(b)); }

}  // namespace

void validateCloudParams(const CloudParams& p) {
  check("planet_radius_m", p.planet_radius_m, 1e3, 1e9);
  validateClouds(p);
}

PhaseFunction cloudPhaseFunction(const CloudParams& p) {
  PhaseFunction f;
  if (p.phase == CloudPhase::Droplet) {
    f.kind = PhaseFunction::Kind::JendersieDeon;
    f.diameter_um = p.droplet_diameter_um;
  } else {
    f.kind = PhaseFunction::Kind::TwoLobeHG;
    f.g = p.g_forward;
    f.g_back = p.g_back;
    f.weight = p.forward_weight;
  }
  validatePhase(f);
  return f;
}

std::shared_ptr<const clouds::CloudVolumes> sharedCloudVolumes(std::uint32_t seed, const clouds::VolumeSizes& sizes,
                                                               int threads) {
  static std::mutex mutex;
  static std::map<std::pair<std::uint32_t, clouds::VolumeSizes>, std::shared_ptr<const clouds::CloudVolumes>> cache;
  std::lock_guard<std::mutex> lock(mutex);  // a second caller waits for the bake, never repeats it
  auto& slot = cache[{seed, sizes}];
  if (!slot) slot = std::make_shared<const clouds::CloudVolumes>(clouds::bakeCloudVolumes(seed, threads, sizes));
  return slot;
}

CloudField::CloudField(const CloudParams& params, const CloudFieldOptions& options)
    : params_(params), options_(options) {
  validateCloudParams(params_);
  if (!(options_.majorant_scale > 0 && options_.majorant_scale <= 1e6))
    throw std::invalid_argument("CloudFieldOptions.majorant_scale must be in (0, 1e6]");
  if (homogeneous()) {
    if (!(options_.homogeneous_density <= 1e6))
      throw std::invalid_argument("CloudFieldOptions.homogeneous_density must be in [0, 1e6]");
    return;
  }
  if (options_.volume_sizes.weather % 4 != 0)
    throw std::invalid_argument("CloudFieldOptions.volume_sizes.weather must be a multiple of 4");
  volumes_ = sharedCloudVolumes(static_cast<std::uint32_t>(params_.seed), options_.volume_sizes, options_.threads);
  base_max_ = volumes_->base.maxValue(0);
  buildWeatherBlocks();
}

void CloudField::buildWeatherBlocks() {
  const clouds::Volume2& w = volumes_->weather;
  WeatherBlocks& b = blocks_;
  b.blocks = w.n / b.texels_per_block;
  const size_t nb = static_cast<size_t>(b.blocks) * static_cast<size_t>(b.blocks);
  b.max_cov.assign(nb, 0.0);
  b.min_type.assign(nb, 1e300);
  b.max_type.assign(nb, -1e300);
  b.max_dens.assign(nb, 0.0);
  for (int j = 0; j < w.n; ++j)
    for (int i = 0; i < w.n; ++i) {
      const size_t k = static_cast<size_t>(j / b.texels_per_block) * static_cast<size_t>(b.blocks) +
                       static_cast<size_t>(i / b.texels_per_block);
      b.max_cov[k] = std::max(b.max_cov[k], w.texel(i, j, 0));
      b.min_type[k] = std::min(b.min_type[k], w.texel(i, j, 1));
      b.max_type[k] = std::max(b.max_type[k], w.texel(i, j, 1));
      b.max_dens[k] = std::max(b.max_dens[k], w.texel(i, j, 2));
    }
}

double CloudField::altitude(const Vec3& p) const {
  const double R = params_.planet_radius_m;
  const double r = std::sqrt(p.x * p.x + p.y * p.y + (p.z + R) * (p.z + R));
  // |p - c|^2 - R^2 = |p|^2 + 2 R z, divided by |p - c| + R: no cancellation.
  return (p.x * p.x + p.y * p.y + p.z * p.z + 2 * R * p.z) / (r + R);
}

void CloudField::cloudCoordinates(const Vec3& p, double& qx, double& qy) const {
  qx = p.x + params_.offset_m[0] + params_.wind_mps[0] * params_.time_s;
  qy = p.y + params_.offset_m[1] + params_.wind_mps[1] * params_.time_s;
}

double CloudField::density(const Vec3& p) const {
  const CloudParams& c = params_;
  const double h = altitude(p);
  if (!(h >= c.bottom_m && h <= c.top_m)) return 0;
  if (homogeneous()) return options_.homogeneous_density;
  const double hn = (h - c.bottom_m) / (c.top_m - c.bottom_m);
  double qx = 0, qy = 0;
  cloudCoordinates(p, qx, qy);
  const clouds::Volume2& weather = volumes_->weather;
  const clouds::LinearTap wx = clouds::linearTap(qx / c.weather_period_m, weather.n);
  const clouds::LinearTap wy = clouds::linearTap(qy / c.weather_period_m, weather.n);
  auto weatherChannel = [&](int ch) {
    const double a = weather.texel(wx.i0, wy.i0, ch) + (weather.texel(wx.i1, wy.i0, ch) - weather.texel(wx.i0, wy.i0, ch)) * wx.w1;
    const double b = weather.texel(wx.i0, wy.i1, ch) + (weather.texel(wx.i1, wy.i1, ch) - weather.texel(wx.i0, wy.i1, ch)) * wx.w1;
    return a + (b - a) * wy.w1;
  };
  const double coverage = saturate(weatherChannel(0) - 1 + 2 * c.coverage);
  if (coverage <= 0) return 0;  // s = 0 when c = 0 (section 5)
  const double type = saturate(c.cloud_type + c.type_variation * (weatherChannel(1) - 0.5));
  const double profile = saturate(hn / 0.1) * saturate((profileTop(type) - hn) / profileFall(type));
  if (profile <= 0) return 0;
  const double B = volumes_->base.sample({qx / c.base_scale_m, qy / c.base_scale_m, h / c.base_scale_m}, 0);
  const double s = saturate(remap(B, 1 - coverage, 1, 0, 1)) * profile;
  if (s <= 0) return 0;
  double eroded = s;
  if (c.detail_strength > 0) {
    const clouds::Volume2& curl = volumes_->curl;
    const double u = qx / c.base_scale_m, v = qy / c.base_scale_m;
    const double cx = curl.sample(u, v, 0), cy = curl.sample(u, v, 1);
    const Vec3 ud{(qx + c.curl_distortion_m * cx) / c.detail_scale_m, (qy + c.curl_distortion_m * cy) / c.detail_scale_m,
                  h / c.detail_scale_m};
    const double D = volumes_->detail.sample(ud, 0);
    const double m = saturate(4 * hn - 1);
    const double e = c.detail_strength * (D + ((1 - D) - D) * m);  // mix(D, 1 - D, m)
    eroded = saturate(remap(s, e, 1, 0, 1));
  }
  return eroded * weatherChannel(2);
}

double CloudField::densityBound(double h_lo, double h_hi, double qx0, double qx1, double qy0, double qy1) const {
  const CloudParams& c = params_;
  h_lo = std::max(h_lo, c.bottom_m);
  h_hi = std::min(h_hi, c.top_m);
  if (!(h_lo <= h_hi)) return 0;
  if (homogeneous()) return options_.homogeneous_density;
  const double hn_lo = (h_lo - c.bottom_m) / (c.top_m - c.bottom_m);
  const double hn_hi = (h_hi - c.bottom_m) / (c.top_m - c.bottom_m);
  // Weather texels under the footprint: a bilinear lookup at u touches texels floor(u N - 0.5)
  // and the next one, so the index range is [floor(u0 N - 0.5), floor(u1 N - 0.5) + 1].
  const int n = volumes_->weather.n, tpb = blocks_.texels_per_block, nb = blocks_.blocks;
  auto blockRange = [&](double q0, double q1, std::int64_t& b0, std::int64_t& count) {
    const double u0 = q0 / c.weather_period_m, u1 = q1 / c.weather_period_m;
    if (u1 - u0 >= 1) {
      b0 = 0;
      count = nb;
      return;
    }
    const double base = std::floor(u0);  // shift into [0, 1) + a small range: indices stay small
    const auto i0 = static_cast<std::int64_t>(std::floor((u0 - base) * n - 0.5));
    const auto i1 = static_cast<std::int64_t>(std::floor((u1 - base) * n - 0.5)) + 1;
    // One texel of slack each side: a point on a texel boundary may round either way.
    b0 = static_cast<std::int64_t>(floorDiv(i0 - 1, tpb));
    const auto b1 = static_cast<std::int64_t>(floorDiv(i1 + 1, tpb));
    count = std::min<std::int64_t>(b1 - b0 + 1, nb);
  };
  std::int64_t bx0 = 0, nx = 0, by0 = 0, ny = 0;
  blockRange(qx0, qx1, bx0, nx);
  blockRange(qy0, qy1, by0, ny);
  double cov = 0, tmin = 1e300, tmax = -1e300, dens = 0;
  for (std::int64_t j = 0; j < ny; ++j) {
    const auto bj = static_cast<size_t>(clouds::wrapLattice(by0 + j, nb));
    for (std::int64_t i = 0; i < nx; ++i) {
      const size_t k = bj * static_cast<size_t>(nb) + static_cast<size_t>(clouds::wrapLattice(bx0 + i, nb));
      cov = std::max(cov, blocks_.max_cov[k]);
      tmin = std::min(tmin, blocks_.min_type[k]);
      tmax = std::max(tmax, blocks_.max_type[k]);
      dens = std::max(dens, blocks_.max_dens[k]);
    }
  }
  const double c_max = saturate(cov - 1 + 2 * c.coverage);
  if (c_max <= 0) return 0;
  const double t_lo = saturate(c.cloud_type + c.type_variation * (tmin - 0.5));
  const double t_hi = saturate(c.cloud_type + c.type_variation * (tmax - 0.5));
  const double h_max = saturate(hn_hi / 0.1) * saturate((profileTop(t_hi) - hn_lo) / profileFall(t_lo));
  return saturate(remap(base_max_, 1 - c_max, 1, 0, 1)) * h_max * dens;
}

double CloudField::majorant(const Vec3& a, const Vec3& b) const {
  const double R = params_.planet_radius_m;
  // Exact altitude range of the segment: the highest point is an end, the lowest the point
  // closest to the planet centre (clamped to the segment).
  const Vec3 ac{a.x, a.y, a.z + R};
  const Vec3 ab{b.x - a.x, b.y - a.y, b.z - a.z};
  const double len2 = ab.x * ab.x + ab.y * ab.y + ab.z * ab.z;
  const double ts = len2 > 0 ? std::clamp(-(ac.x * ab.x + ac.y * ab.y + ac.z * ab.z) / len2, 0.0, 1.0) : 0.0;
  const double ha = altitude(a), hb = altitude(b);
  const double hs = altitude({a.x + ts * ab.x, a.y + ts * ab.y, a.z + ts * ab.z});
  // 1 um of slack: points on the segment computed as o + t d round by ~1e-9 m.
  const double h_lo = std::min({ha, hb, hs}) - 1e-6, h_hi = std::max(ha, hb) + 1e-6;
  double qa[2], qb[2];
  cloudCoordinates(a, qa[0], qa[1]);
  cloudCoordinates(b, qb[0], qb[1]);
  const double rho = densityBound(h_lo, h_hi, std::min(qa[0], qb[0]), std::max(qa[0], qb[0]),
                                  std::min(qa[1], qb[1]), std::max(qa[1], qb[1]));
  return params_.extinction_per_m * rho * (1 + 1e-12) * options_.majorant_scale;
}

}  // namespace sky::ref
