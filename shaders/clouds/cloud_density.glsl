// Cloud density at a point (docs/clouds.md section 5). Needs contract/cloud_block.glsl. Points are in
// the world frame of the sky passes (origin on the ground below the camera, +Z up, m), the
// altitude h is passed in (computed stably by the caller, never as |p - c| - R_g in float).
layout(binding = UNIT_CLOUD_BASE) uniform sampler3D cloud_base_noise;
layout(binding = UNIT_CLOUD_DETAIL) uniform sampler3D cloud_detail_noise;
layout(binding = UNIT_CLOUD_CURL) uniform sampler2D cloud_curl_noise;
layout(binding = UNIT_CLOUD_WEATHER) uniform sampler2D cloud_weather;

float cloudSaturate(float v) { return clamp(v, 0.0, 1.0); }
float cloudRemap(float v, float a, float b, float c, float d) { return c + (v - a) * (d - c) / (b - a); }

// H(hn, t) = saturate(hn / 0.1) saturate((top(t) - hn) / fall(t)), top = 0.3 + 0.7 t,
// fall = 0.1 + 0.3 t: a rounded base, a top that rises and softens with the type.
float cloudHeightProfile(float hn, float t) {
  if (hn < 0.0 || hn > 1.0) return 0.0;
  return cloudSaturate(hn / 0.1) * cloudSaturate((0.3 + 0.7 * t - hn) / (0.1 + 0.3 * t));
}

// Normalised height hn = (h - bottom) / (top - bottom).
float cloudNormalizedHeight(float h) { return (h - clouds.layer.x) / (clouds.layer.y - clouds.layer.x); }

// The weather map (coverage, type, density) over the ground point xy: q / weather_period_m.
vec3 cloudWeather(vec2 xy) {
  return textureLod(cloud_weather, xy * clouds.inv_scale.x + clouds.origin_weather_base.xy, 0.0).rgb;
}

// The field coordinates of p (shaders' local frame) relative to the tile origins: q - q_origin =
// the world-plane x, y of p's offset from the camera's ground point (the local frame turned to
// the world's axes; the identity for a camera above the world origin).
vec2 cloudFieldXY(vec3 p) { return vec2(dot(clouds.field_x.xyz, p), dot(clouds.field_y.xyz, p)); }

// rho(p) without the erosion when `detail` is false (the coarse probe of empty-space skipping:
// erosion only lowers rho, so the base shape is a bound of the full density).
float cloudDensity(vec3 p, float h, bool detail) {
  const float hn = cloudNormalizedHeight(h);
  if (hn < 0.0 || hn > 1.0) return 0.0;
  const vec2 xy = cloudFieldXY(p);
  const vec3 w = cloudWeather(xy);
  const float c = cloudSaturate(w.r - 1.0 + 2.0 * clouds.shape.x);
  if (c <= 0.0) return 0.0;
  const float t = cloudSaturate(clouds.shape.y + clouds.shape.z * (w.g - 0.5));
  const float H = cloudHeightProfile(hn, t);
  if (H <= 0.0) return 0.0;
  // u_b = (q.x, q.y, h) / base_scale_m.
  const vec2 qb = xy * clouds.inv_scale.y + clouds.origin_weather_base.zw;
  const float B = textureLod(cloud_base_noise, vec3(qb, h * clouds.inv_scale.y), 0.0).r;
  const float s = cloudSaturate(cloudRemap(B, 1.0 - c, 1.0, 0.0, 1.0)) * H;
  if (s <= 0.0) return 0.0;
  float s_eroded = s;
  if (detail && clouds.shape.w > 0.0) {
    // u_d = (q + curl_distortion_m C(q / base_scale_m), h) / detail_scale_m.
    const vec2 C = textureLod(cloud_curl_noise, qb, 0.0).rg;
    const vec2 qd = xy * clouds.inv_scale.z + clouds.origin_detail.xy + clouds.inv_scale.w * clouds.inv_scale.z * C;
    const float D = textureLod(cloud_detail_noise, vec3(qd, h * clouds.inv_scale.z), 0.0).r;
    // Wispy at the base, billowy above.
    const float e = clouds.shape.w * mix(D, 1.0 - D, cloudSaturate(4.0 * hn - 1.0));
    s_eroded = cloudSaturate(cloudRemap(s, e, 1.0, 0.0, 1.0));
  }
  return s_eroded * w.b;
}
