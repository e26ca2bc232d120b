#version 450 core
#extension GL_GOOGLE_include_directive : enable
// terrain: Lambertian ground in physical units, lit by the sun through the atmosphere
// (transmittance LUT) and by the sky (irradiance LUT; the normal's share of the sky dome taken
// as (1 + n.z) / 2). This is what an engine's own surface shader does with the LUTs.
// With clouds (TERRAIN_CLOUDS 1) the sun term is multiplied by the clouds' transmittance towards
// the sun at the surface point (cloud_ground_shadow.glsl); the sky term is left unshadowed
// (docs/clouds.md section 6).
#ifndef TERRAIN_CLOUDS
#define TERRAIN_CLOUDS 0
#endif
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "../model/lut_mapping.glsl"
#include "../atmosphere/transmittance_lookup.glsl"
#if TERRAIN_CLOUDS
#include "../common/ray_sphere.glsl"
#include "../contract/cloud_block.glsl"
#include "../clouds/cloud_density.glsl"
#include "../clouds/cloud_phase.glsl"
#include "../clouds/cloud_shell.glsl"
#include "../clouds/cloud_march.glsl"
#include "../clouds/cloud_ground_shadow.glsl"
#endif

layout(binding = UNIT_IRRADIANCE) uniform sampler2D irradiance_lut;
#include "../contract/passes/terrain.glsl"
layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 0) out vec4 out_radiance;

void main() {
  const float R = atmosphere.bottom_radius;
  // Planet-centred position and local up (the world origin is on the ground below the camera).
  const vec3 p = world_position + vec3(0.0, 0.0, R);
  const float r = length(p);
  const vec3 up = p / r;
  const vec3 s = view.sun_direction.xyz;
  const float mu_s = dot(up, s);
  const float h = max(r - R, 0.0);
  const vec3 n = normalize(world_normal);
  const vec3 E = atmosphere.solar_irradiance.rgb;
  vec3 direct = E * lookupSunTransmittance(max(r, R), mu_s) * max(dot(n, s), 0.0);
#if TERRAIN_CLOUDS
  if (dot(n, s) > 0.0 && mu_s > 0.0) {
    // Altitude for the clouds from A = r^2 - R^2 = x^2 + y^2 + z (2 R + z), h = A / (r + R): no
    // planet-scale cancellation (the layer's base is a few km up).
    const vec3 w = world_position;
    const float A = dot(w.xy, w.xy) + w.z * (2.0 * R + w.z);
    direct *= cloudSunTransmittance(w, max(A / (sqrt(max(R * R + A, 0.0)) + R), 0.0), s);
  }
#endif
  const vec2 uv = irradianceUvFromHMuS(R, atmosphere.top_radius, h, mu_s, vec2(textureSize(irradiance_lut, 0)));
  // The LUT holds ln E (irradiance_lut.comp).
  const vec3 sky = exp(textureLod(irradiance_lut, uv, 0.0).rgb) * 0.5 * (1.0 + dot(n, up));
  out_radiance = vec4(params.albedo.rgb / PI * (direct + sky), 1.0);
}
