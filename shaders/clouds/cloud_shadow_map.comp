#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_shadow_map: the clouds' optical depth towards the sun over a square around the camera,
// orthographic from the sun. Texel (i, j) is the line through P = O + x u + y v (the map's
// plane through its centre O, perpendicular to the sun direction s; x, y at texel centres over
// [-W, W]) along -s, parameterised by lambda (distance from P away from the sun). Stored:
//   range (RG32F):  lambda_in, lambda_out: where the line enters the shell from the sun's side
//                   and where it leaves it (or meets the ground);
//   depth (R32F, kCloudShadowSlices slices): tau(lambda_k) = int_{lambda_in}^{lambda_k} sigma_t
//                   at lambda_k = lambda_in + k / (K - 1) (lambda_out - lambda_in), by two
//                   midpoint samples per slice interval.
// cloud_march.glsl (CLOUD_SHADOW_MAP 1) reads tau at a sample by its (x, y, lambda).
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../contract/cloud_block.glsl"
#include "cloud_density.glsl"
#include "cloud_shell.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, r32f) uniform writeonly image3D shadow_depth;
layout(binding = IMAGE_OUT_1, rg32f) uniform writeonly image2D shadow_range;

// Altitude at distance t from a point at altitude h along cosine mu (stable: no r^2 - R^2 by
// cancellation).
float shadowAltitudeAt(float R, float h, float mu, float t) {
  const float A = h * (2.0 * R + h) + t * (2.0 * (R + h) * mu + t);
  return A / (sqrt(max(R * R + A, 0.0)) + R);
}

void main() {
  const ivec3 size = imageSize(shadow_depth);
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, size.xy))) return;
  const int K = size.z;
  const float R = atmosphere.bottom_radius;
  const vec3 s = view.sun_direction.xyz;
  const float W = clouds.shadow_u.w;
  const vec2 xy = ((vec2(texel) + 0.5) / vec2(size.xy) * 2.0 - 1.0) * W;
  const vec3 P = clouds.shadow_origin.xyz + xy.x * clouds.shadow_u.xyz + xy.y * clouds.shadow_v.xyz;
  // P's altitude: A = x^2 + y^2 + z (2 R + z) = r^2 - R^2.
  const float A = dot(P.xy, P.xy) + P.z * (2.0 * R + P.z);
  const float h = A / (sqrt(R * R + A) + R);
  const vec3 n = normalize(vec3(P.xy, R + P.z));
  const float mu = dot(n, -s);
  float a0, a1, g0, g1;
  float lambda_in = 0.0, lambda_out = 0.0;
  if (cloudSphereRoots(R + h, mu, h - clouds.layer.y, R + clouds.layer.y, a0, a1)) {
    lambda_in = a0;
    lambda_out = a1;
    if (cloudSphereRoots(R + h, mu, h, R, g0, g1) && g0 > a0) lambda_out = min(lambda_out, g0);
  }
  imageStore(shadow_range, texel, vec4(lambda_in, lambda_out, 0.0, 0.0));
  const float slice = (lambda_out - lambda_in) / float(K - 1);
  float tau = 0.0;
  imageStore(shadow_depth, ivec3(texel, 0), vec4(0.0));
  for (int k = 1; k < K; ++k) {
    for (int half_step = 0; half_step < 2; ++half_step) {
      const float lambda = lambda_in + (float(k - 1) + 0.25 + 0.5 * float(half_step)) * slice;
      const vec3 p = P - lambda * s;
      tau += clouds.layer.z * cloudDensity(p, shadowAltitudeAt(R, h, mu, lambda), true) * 0.5 * slice;
    }
    imageStore(shadow_depth, ivec3(texel, k), vec4(tau));
  }
}
