#include "clouds/cloud_params.h"

#include <cmath>

#include "sky/model/atmosphere.h"

namespace sky {
namespace {

// The fractional part of q(g) = g_world.xy + offset_m + wind_mps time_s, the field coordinate
// of the camera's ground point, in tiles of `period` m, in double: q reaches ~2e9 m, where
// float keeps no fraction of a 600 m tile.
void tileOrigin(const CloudsDesc& c, const FrameView& v, double period, contract::vec4& out, size_t first) {
  const double g[2] = {v.ground_world.x, v.ground_world.y};
  for (size_t i = 0; i < 2; ++i) {
    const double q = g[i] + c.offset_m[i] + c.wind_mps[i] * c.time_s;
    const double u = q / period;
    out[first + i] = static_cast<float>(u - std::floor(u));
  }
}

}  // namespace

contract::CloudBlock makeCloudBlock(const CloudsDesc& c, const FrameView& view) {
  contract::CloudBlock g{};
  auto f = [](double v) { return static_cast<float>(v); };
  g.layer = {{f(c.bottom_m), f(c.top_m), f(c.extinction_per_m), f(c.albedo)}};
  g.shape = {{f(c.coverage), f(c.cloud_type), f(c.type_variation), f(c.detail_strength)}};
  g.inv_scale = {{f(1.0 / c.weather_period_m), f(1.0 / c.base_scale_m), f(1.0 / c.detail_scale_m), f(c.curl_distortion_m)}};
  tileOrigin(c, view, c.weather_period_m, g.origin_weather_base, 0);
  tileOrigin(c, view, c.base_scale_m, g.origin_weather_base, 2);
  tileOrigin(c, view, c.detail_scale_m, g.origin_detail, 0);
  // The world's x and y axes in the local frame: columns of R (glm: R[col]).
  for (int k = 0; k < 3; ++k) {
    g.field_x[static_cast<size_t>(k)] = f(view.local_from_world[0][k]);
    g.field_y[static_cast<size_t>(k)] = f(view.local_from_world[1][k]);
  }
  g.phase_hg = {{f(c.g_forward), f(c.g_back), f(c.forward_weight), 0.0f}};
  // Jendersie and d'Eon 2023's published fit (model data): the HG + Draine mixture's parameters.
  const model::JendersieDeonFit fit = model::jendersieDeonFit(c.droplet_diameter_um);
  g.phase_droplet = {{f(fit.g_hg), f(fit.g_d), f(fit.alpha), f(fit.w_d)}};
  g.multiple = {{f(c.ms_attenuation), f(c.ms_contribution), f(c.ms_eccentricity), 0.0f}};
  g.steps = {{c.quality.steps, c.quality.light_steps, c.ms_octaves,
              c.phase == CloudPhase::Droplet ? contract::CLOUD_PHASE_DROPLET : contract::CLOUD_PHASE_TWO_LOBE_HG}};
  g.flags = {{c.ambient ? 1 : 0, c.powder ? 1 : 0, 0, 0}};
  // Shadow map frame: u horizontal and perpendicular to the sun (the x axis when the sun is at
  // the zenith), v = s x u; centred above the camera's ground point at mid-layer.
  const glm::dvec3 s = view.sun_local;
  glm::dvec3 u(-s.y, s.x, 0.0);
  const double lu = std::hypot(u.x, u.y);
  u = lu < 1e-6 ? glm::dvec3(1, 0, 0) : u / lu;
  const glm::dvec3 v = glm::cross(s, u);
  const double h_mid = 0.5 * (c.bottom_m + c.top_m);
  g.shadow_u = {{f(u.x), f(u.y), f(u.z), f(kCloudShadowHalfWidthM)}};
  g.shadow_v = {{f(v.x), f(v.y), f(v.z), 0.0f}};
  g.shadow_origin = {{0.0f, 0.0f, f(h_mid), f(h_mid)}};
  return g;
}

}  // namespace sky
