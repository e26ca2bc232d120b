// The view block (contract/view_block.glsl) and the rays of a pixel.
#ifndef SKY_EQUIRECT
#define SKY_EQUIRECT 0  // 1: equirectangular capture around the sun's azimuth
#endif
#include "../contract/view_block.glsl"

// The camera-relative position of the point at window depth `depth` ([0, 1]) under the pixel
// at `frag` (viewport-relative, gl_FragCoord convention).
vec3 positionFromDepth(vec2 frag, float depth) {
  const vec2 ndc = 2.0 * frag / view.viewport - 1.0;
  const float z = view.depth_params.z > 0.5 ? depth : 2.0 * depth - 1.0;
  const vec4 p = view.clip_to_local * vec4(ndc, z, 1.0);
  return p.xyz / p.w;
}

// Whether window depth `depth` holds geometry (not the cleared far value).
bool depthHasGeometry(float depth) { return depth != view.depth_params.y; }

// Distance from the camera to the surface at window depth `depth` under the pixel at `frag`.
float distanceFromDepth(vec2 frag, float depth) { return length(positionFromDepth(frag, depth)); }

// View direction of the pixel whose centre is `frag` (viewport-relative, origin bottom-left).
// Image row 0 is the top row: the readback flips rows.
vec3 viewDirection(vec2 frag) {
#if SKY_EQUIRECT
  // Column i looks at azimuth sun + 2 pi (i + 0.5) / W, row j at zenith angle pi (j + 0.5) / H.
  const float row_from_top = view.viewport.y - frag.y;  // (j + 0.5)
  const float phi = view.sun_azimuth + 2.0 * PI * frag.x / view.viewport.x;
  const float theta = PI * row_from_top / view.viewport.y;
  return vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
#else
  const vec2 ndc = 2.0 * frag / view.viewport - 1.0;
  const vec4 p = view.clip_to_local * vec4(ndc, view.depth_params.x, 1.0);
  return normalize(p.xyz / p.w);
#endif
}
