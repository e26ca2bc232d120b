#include "clouds/cloud_params.h"

#include <cmath>

namespace sky {
namespace {

// The fractional part of the cloud-field origin q0 = offset_m + wind_mps time_s in tiles of
// `period` m, in double: q0 reaches ~2e9 m, where float keeps no fraction of a 600 m tile.
void tileOrigin(const CloudsDesc& c, double period, float out[2]) {
  for (int i = 0; i < 2; ++i) {
    const double q0 = c.offset_m[i] + c.wind_mps[i] * c.time_s;
    const double u = q0 / period;
    out[i] = static_cast<float>(u - std::floor(u));
  }
}

}  // namespace

DropletPhaseFit dropletPhaseFit(double d) {
  return {std::exp(-0.0990567 / (d - 1.67154)), std::exp(-2.20679 / (d + 3.91029) - 0.428934),
          std::exp(3.62489 - 8.29288 / (d + 5.52825)), std::exp(-0.599085 / (d - 0.641583) - 0.665888)};
}

GpuClouds makeGpuClouds(const Scene& scene) {
  const CloudsDesc& c = scene.clouds;
  GpuClouds g{};
  auto f = [](double v) { return static_cast<float>(v); };
  g.layer[0] = f(c.bottom_m);
  g.layer[1] = f(c.top_m);
  g.layer[2] = f(c.extinction_per_m);
  g.layer[3] = f(c.albedo);
  g.shape[0] = f(c.coverage);
  g.shape[1] = f(c.cloud_type);
  g.shape[2] = f(c.type_variation);
  g.shape[3] = f(c.detail_strength);
  g.inv_scale[0] = f(1.0 / c.weather_period_m);
  g.inv_scale[1] = f(1.0 / c.base_scale_m);
  g.inv_scale[2] = f(1.0 / c.detail_scale_m);
  g.inv_scale[3] = f(c.curl_distortion_m);
  tileOrigin(c, c.weather_period_m, g.origin_weather_base);
  tileOrigin(c, c.base_scale_m, g.origin_weather_base + 2);
  tileOrigin(c, c.detail_scale_m, g.origin_detail);
  g.phase_hg[0] = f(c.g_forward);
  g.phase_hg[1] = f(c.g_back);
  g.phase_hg[2] = f(c.forward_weight);
  const DropletPhaseFit fit = dropletPhaseFit(c.droplet_diameter_um);
  g.phase_droplet[0] = f(fit.g_hg);
  g.phase_droplet[1] = f(fit.g_d);
  g.phase_droplet[2] = f(fit.alpha);
  g.phase_droplet[3] = f(fit.w_d);
  g.multiple[0] = f(c.ms_attenuation);
  g.multiple[1] = f(c.ms_contribution);
  g.multiple[2] = f(c.ms_eccentricity);
  g.steps[0] = c.quality.steps;
  g.steps[1] = c.quality.light_steps;
  g.steps[2] = c.ms_octaves;
  g.steps[3] = c.phase == CloudPhase::Droplet ? 1 : 0;
  g.flags[0] = c.ambient ? 1 : 0;
  g.flags[1] = c.powder ? 1 : 0;
  // Shadow map frame: u horizontal and perpendicular to the sun (the x axis when the sun is at
  // the zenith), v = s x u; centred above the camera's ground point at mid-layer.
  const double kDeg = 3.14159265358979323846 / 180.0;
  const double zs = scene.sun.zenith_deg * kDeg, as = scene.sun.azimuth_deg * kDeg;
  const double s[3] = {std::sin(zs) * std::cos(as), std::sin(zs) * std::sin(as), std::cos(zs)};
  double u[3] = {-s[1], s[0], 0.0};
  const double lu = std::hypot(u[0], u[1]);
  if (lu < 1e-6) {
    u[0] = 1;
    u[1] = 0;
  } else {
    u[0] /= lu;
    u[1] /= lu;
  }
  const double v[3] = {s[1] * u[2] - s[2] * u[1], s[2] * u[0] - s[0] * u[2], s[0] * u[1] - s[1] * u[0]};
  const double h_mid = 0.5 * (c.bottom_m + c.top_m);
  for (int i = 0; i < 3; ++i) {
    g.shadow_u[i] = f(u[i]);
    g.shadow_v[i] = f(v[i]);
  }
  g.shadow_u[3] = f(kCloudShadowHalfWidthM);
  g.shadow_origin[0] = 0;
  g.shadow_origin[1] = 0;
  g.shadow_origin[2] = f(h_mid);
  g.shadow_origin[3] = f(h_mid);
  return g;
}

}  // namespace sky
