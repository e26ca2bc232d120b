// The camera and sun of one view, in the local frame at the camera: +Z up, camera on the
// planet's +Z axis at altitude camera_altitude. Must match engine/src/frame/view_params.h.
#ifndef SKY_EQUIRECT
#define SKY_EQUIRECT 0  // 1: equirectangular capture around the sun's azimuth
#endif
layout(std140, binding = 1) uniform ViewBlock {
  vec4 camera_right;     // xyz unit vectors of the perspective camera
  vec4 camera_up;
  vec4 camera_forward;
  vec4 sun_direction;    // xyz: unit vector towards the sun's centre
  vec2 viewport;         // pixels
  float tan_half_fov;    // vertical
  float camera_altitude; // m above the ground
  float sun_azimuth;     // radians, from +X towards +Y (equirect column 0 looks this way)
  int primary_steps;
  int light_steps;
  float pad0;
  mat4 view_projection;  // world (origin on the ground below the camera, +Z up, m) -> clip
  vec4 depth_range;      // x: near, y: far (m) of view_projection
} view;

// Distance along the pixel's ray to the surface behind window depth `depth` ([0, 1]).
float distanceFromDepth(float depth, vec3 d) {
  const float n = view.depth_range.x, f = view.depth_range.y;
  const float z_eye = 2.0 * n * f / ((f + n) - (2.0 * depth - 1.0) * (f - n));
  return z_eye / max(dot(d, view.camera_forward.xyz), 1e-6);
}

// View direction of the pixel whose centre is gl_FragCoord (origin bottom-left). Image row 0
// is the top row: the readback flips rows.
vec3 viewDirection(vec2 frag) {
  const float row_from_top = view.viewport.y - frag.y;  // (j + 0.5)
#if SKY_EQUIRECT
  // Column i looks at azimuth sun + 2 pi (i + 0.5) / W, row j at zenith angle pi (j + 0.5) / H.
  const float phi = view.sun_azimuth + 2.0 * PI * frag.x / view.viewport.x;
  const float theta = PI * row_from_top / view.viewport.y;
  return vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
#else
  const float aspect = view.viewport.x / view.viewport.y;
  const float x = (2.0 * frag.x / view.viewport.x - 1.0) * view.tan_half_fov * aspect;
  const float y = (1.0 - 2.0 * row_from_top / view.viewport.y) * view.tan_half_fov;
  return normalize(view.camera_forward.xyz + x * view.camera_right.xyz + y * view.camera_up.xyz);
#endif
}
