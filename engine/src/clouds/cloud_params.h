#pragma once
// The cloud block (std140; mirrors shaders/clouds/cloud_params.glsl): the scene's cloud fields
// as the shaders read them, with what the CPU derives in double (tile origins, phase fit).
#include "sky/frame_plan.h"
#include "sky/scene.h"

namespace sky {

struct alignas(16) GpuClouds {
  float layer[4];                // bottom_m, top_m, extinction_per_m, albedo
  float shape[4];                // coverage, cloud_type, type_variation, detail_strength
  float inv_scale[4];            // 1/weather_period_m, 1/base_scale_m, 1/detail_scale_m, curl_distortion_m
  float origin_weather_base[4];  // fract(q0 / weather_period_m).xy, fract(q0 / base_scale_m).xy
  float origin_detail[4];        // fract(q0 / detail_scale_m).xy
  float phase_hg[4];             // g_forward, g_back, forward_weight
  float phase_droplet[4];        // Jendersie-d'Eon fit: g_hg, g_d, alpha, w_d
  float multiple[4];             // Wrenninge a, b, c
  int steps[4];                  // view steps, light steps, ms_octaves, phase kind
  int flags[4];                  // ambient, powder
  float shadow_u[4];             // cloud shadow map: unit u perpendicular to the sun, half-width (m)
  float shadow_v[4];             // unit v = s x u
  float shadow_origin[4];        // centre (world frame, m), its altitude
};
static_assert(sizeof(GpuClouds) == 208);

// Half-width of the cloud shadow map's square around the camera (m): 60 km across covers what
// the light reaches the visible clouds through at moderate sun heights; beyond it the light
// march (if any) serves.
inline constexpr double kCloudShadowHalfWidthM = 30000;


// Jendersie and d'Eon 2023, eqs. (7)-(10) (5 <= d <= 50 um): the HG + Draine mixture's
// parameters for droplets of diameter d.
struct DropletPhaseFit {
  double g_hg, g_d, alpha, w_d;
};
DropletPhaseFit dropletPhaseFit(double diameter_um);

// The cloud block for a scene (its clouds and the sun, which orients the shadow map).
GpuClouds makeGpuClouds(const Scene& scene);

}  // namespace sky
