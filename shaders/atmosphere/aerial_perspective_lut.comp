#version 450 core
#extension GL_GOOGLE_include_directive : enable
// aerial_perspective_lut: in-scattering and transmittance from the camera to every froxel of the
// view frustum (Hillaire 2020, section 5.5), for the atmosphere between the camera and opaque
// geometry. x, y: the screen (texel centres), z: distance t = D_max w^2 with w texel-centred, so
// slices crowd near the camera. Each invocation marches one column front to back.
// Image 0: rgb in-scattered radiance (W m^-2 sr^-1 nm^-1); image 1: rgb transmittance.
// AP_CLOUD_SHADOWS 1 (clouds.quality.shadow_atmosphere): each sample's single-scattering sun
// term times the clouds' transmittance towards the sun, e^-tau with tau from the cloud shadow map
// (cloud_march.glsl's cloudShadowOpticalDepth; 1 outside the map's square): crepuscular rays.
#ifndef AP_CLOUD_SHADOWS
#define AP_CLOUD_SHADOWS 0
#endif
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "phase.glsl"
#include "../model/lut_mapping.glsl"
#include "../model/sh_basis.glsl"
#include "sh_source.glsl"
#include "transmittance_lookup.glsl"
#include "multiple_scattering_lookup.glsl"
#if AP_CLOUD_SHADOWS
#undef CLOUD_SHADOW_MAP
#define CLOUD_SHADOW_MAP 1
#include "../contract/cloud_block.glsl"
#include "../clouds/cloud_density.glsl"
#include "../clouds/cloud_phase.glsl"
#include "../clouds/cloud_shell.glsl"
#include "../clouds/cloud_march.glsl"
float scatteringCloudShadow(vec3 p, vec3 s) {
  float tau;
  return cloudShadowOpticalDepth(p, s, tau) ? exp(-tau) : 1.0;
}
#define SCATTERING_CLOUD_SHADOWS 1
#endif
#include "scattering_march.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image3D inscatter_lut;
layout(binding = IMAGE_OUT_1, rgba32f) uniform writeonly image3D transmittance_lut_ap;
// Locations 2-3: 0, 10 and 11 are cloud_march.glsl's (included for the cloud shadows).
#include "../contract/passes/aerial_perspective_lut.glsl"

void main() {
  const ivec3 size = imageSize(inscatter_lut);
  const ivec2 column = ivec2(gl_GlobalInvocationID.xy);
  if (column.x >= size.x || column.y >= size.y) return;
  // The froxel column through this screen position (gl_FragCoord convention, origin bottom-left).
  const vec2 frag = (vec2(column) + 0.5) / vec2(size.xy) * view.viewport;
  const vec3 d = viewDirection(frag);
  const vec3 s = view.sun_direction.xyz;
  const float h0 = view.camera_altitude;
  const vec3 o = vec3(0.0, 0.0, atmosphere.bottom_radius + h0);
  MarchResult m;
  m.radiance = vec3(0.0);
  m.transmittance = vec3(1.0);
  float t_prev = 0.0;
  for (int k = 0; k < size.z; ++k) {
    const float w = unitFromTexelCoord((float(k) + 0.5) / float(size.z), float(size.z));
    const float t = params.max_distance * w * w;
    marchSegment(o, h0, d, s, t_prev, t, params.steps_per_slice, m);
    t_prev = t;
    imageStore(inscatter_lut, ivec3(column, k), vec4(m.radiance, 1.0));
    imageStore(transmittance_lut_ap, ivec3(column, k), vec4(m.transmittance, 1.0));
  }
}
