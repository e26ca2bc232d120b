#version 450 core
#extension GL_GOOGLE_include_directive : enable
// sky_view_lut (Hillaire 2020, section 5.3): in-scattered radiance towards the camera for every
// view direction, at the camera's altitude and sun zenith; azimuth relative to the sun
// (lut_mapping.glsl). Valid for cameras inside the atmosphere. rgb = radiance, W m^-2 sr^-1 nm^-1:
// in-scattering plus, for rays that end on the planet, the Lambertian ground's reflection of
// sun and sky seen through the ray's transmittance (no sun disc: the sky pass adds it). The
// ground is a function of the view direction alone for a given camera altitude and sun, so it
// belongs here: the sky pass then costs one LUT fetch per pixel (on llvmpipe, which executes both
// sides of a branch, the ground's four fetches cost as much as the sky itself).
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
#include "scattering_march.glsl"

layout(local_size_x = GROUP_SIZE_2D, local_size_y = GROUP_SIZE_2D) in;
layout(binding = IMAGE_OUT_0, rgba32f) uniform writeonly image2D sky_view_lut;
layout(binding = UNIT_IRRADIANCE) uniform sampler2D irradiance_lut;
#include "../contract/passes/sky_view_lut.glsl"

void main() {
  const ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  const ivec2 size = imageSize(sky_view_lut);
  if (texel.x >= size.x || texel.y >= size.y) return;
  const float Rg = atmosphere.bottom_radius;
  const float h0 = view.camera_altitude;
  const float r0 = Rg + h0;
  const vec2 theta_phi = skyViewZenithAzimuthFromUv(Rg, r0, (vec2(texel) + 0.5) / vec2(size), vec2(size));
  const float mu = cos(theta_phi.x);
  const float sin_t = sin(theta_phi.x);
  // Local frame with the sun in the x-z plane (azimuth 0).
  const vec3 d = vec3(sin_t * cos(theta_phi.y), sin_t * sin(theta_phi.y), mu);
  const float mu_s = view.sun_direction.z;
  const vec3 s = vec3(sqrt(max(1.0 - mu_s * mu_s, 0.0)), 0.0, mu_s);
  bool hits_ground;
  float D = viewRayLength(r0, h0, mu, hits_ground);
  // The rows next to the horizon hold its two limits (lut_mapping.glsl): the half decides, not
  // the rounding of a ray at exactly theta_h.
  const bool ground_half = texel.y >= size.y / 2;
  if (hits_ground != ground_half) {
    hits_ground = ground_half;
    D = ground_half ? sqrt(max(h0 * (r0 + Rg), 0.0))  // to the tangent point
                    : distanceToTopFromInside(r0, mu, h0 - (atmosphere.top_radius - Rg), atmosphere.top_radius);
  }
  const MarchResult m = marchScattering(vec3(0.0, 0.0, r0), h0, d, s, D, params.ray_steps, false);
  vec3 radiance = m.radiance;
  if (hits_ground) {
    // L_ground = rho / pi (E_sun T_sun(mu_g) max(mu_g, 0) + E_sky(0, mu_g)), mu_g the sun's
    // cosine at the ground point.
    const vec3 n = normalize(vec3(0.0, 0.0, r0) + D * d);
    const float mu_g = dot(n, s);
    const vec2 uv = irradianceUvFromHMuS(Rg, atmosphere.top_radius, 0.0, mu_g, vec2(textureSize(irradiance_lut, 0)));
    const vec3 E = atmosphere.solar_irradiance.rgb * lookupSunIrradiance(Rg, mu_g) +
                   exp(textureLod(irradiance_lut, uv, 0.0).rgb);  // the LUT holds ln E
    radiance += lookupTransmittanceAlong(r0, mu, D, true) * atmosphere.ground_albedo.rgb / PI * E;
  }
  imageStore(sky_view_lut, texel, vec4(radiance, 1.0));
}
