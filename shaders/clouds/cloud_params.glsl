// The cloud layer as the GPU sees it (std140; mirrors engine/src/clouds/cloud_params.h). Scene
// fields of docs/clouds.md section 7, plus what the CPU derives from them in double: the
// cloud-field origin q0 = offset_m + wind_mps time_s as the fractional tile position of the
// camera's ground point (q0 reaches 2e9 m; in float only its fraction per tile is exact enough).
// Needs bindings.glsl (BLOCK_CLOUDS, UNIT_CLOUD_*).
const int CLOUD_PHASE_TWO_LOBE_HG = 0;
const int CLOUD_PHASE_DROPLET = 1;

layout(std140, binding = BLOCK_CLOUDS) uniform CloudBlock {
  vec4 layer;          // x bottom_m, y top_m, z extinction_per_m, w albedo
  vec4 shape;          // x coverage, y cloud_type, z type_variation, w detail_strength
  vec4 inv_scale;      // x 1/weather_period_m, y 1/base_scale_m, z 1/detail_scale_m, w curl_distortion_m
  vec4 origin_weather_base;  // xy fract(q0 / weather_period_m), zw fract(q0 / base_scale_m)
  vec4 origin_detail;  // xy fract(q0 / detail_scale_m)
  vec4 phase_hg;       // x g_forward, y g_back, z forward_weight
  vec4 phase_droplet;  // Jendersie-d'Eon fit at the droplet diameter: x g_hg, y g_d, z alpha, w w_d
  vec4 multiple;       // Wrenninge: x a (attenuation), y b (contribution), z c (eccentricity)
  ivec4 steps;         // x view steps, y light steps, z ms_octaves, w phase kind
  ivec4 flags;         // x ambient, y powder
  vec4 shadow_u;       // cloud shadow map frame: xyz unit u (perpendicular to the sun), w half-width (m)
  vec4 shadow_v;       // xyz unit v = s x u
  vec4 shadow_origin;  // xyz the map's centre (world frame), w altitude of it (m)
} clouds;
