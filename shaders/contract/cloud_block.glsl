// The cloud layer as the GPU sees it (engine/src/clouds/cloud_params.cpp): the model's fields of
// docs/clouds.md section 7, plus what the CPU derives from them and the view in double: the
// field coordinate of the camera's ground point g, q(g) = g_world.xy + offset_m + wind_mps time_s,
// as fractional tile positions (q reaches 2e9 m; in float only its fraction per tile is exact
// enough), and the world axes in the shaders' local frame (the field is fixed in the world).
#include "prelude.glsl"
#include "bindings.glsl"
#include "enums.glsl"

SKY_BLOCK(CloudBlock, BLOCK_CLOUDS)
  SKY_MEMBER(vec4, layer)          // x bottom_m, y top_m, z extinction_per_m, w albedo
  SKY_MEMBER(vec4, shape)          // x coverage, y cloud_type, z type_variation, w detail_strength
  SKY_MEMBER(vec4, inv_scale)      // x 1/weather_period_m, y 1/base_scale_m, z 1/detail_scale_m, w curl_distortion_m
  SKY_MEMBER(vec4, origin_weather_base)  // xy fract(q0 / weather_period_m), zw fract(q0 / base_scale_m)
  SKY_MEMBER(vec4, origin_detail)  // xy fract(q0 / detail_scale_m)
  SKY_MEMBER(vec4, field_x)        // xyz: the world's x axis in the local frame
  SKY_MEMBER(vec4, field_y)        // xyz: the world's y axis in the local frame
  SKY_MEMBER(vec4, phase_hg)       // x g_forward, y g_back, z forward_weight
  SKY_MEMBER(vec4, phase_droplet)  // Jendersie-d'Eon fit at the droplet diameter: x g_hg, y g_d, z alpha, w w_d
  SKY_MEMBER(vec4, multiple)       // Wrenninge: x a (attenuation), y b (contribution), z c (eccentricity)
  SKY_MEMBER(ivec4, steps)         // x view steps, y light steps, z ms_octaves, w phase kind
  SKY_MEMBER(ivec4, flags)         // x ambient, y powder
  SKY_MEMBER(vec4, shadow_u)       // cloud shadow map frame: xyz unit u (perpendicular to the sun), w half-width (m)
  SKY_MEMBER(vec4, shadow_v)       // xyz unit v = s x u
  SKY_MEMBER(vec4, shadow_origin)  // xyz the map's centre (world frame), w altitude of it (m)
SKY_END_BLOCK(CloudBlock, clouds)
