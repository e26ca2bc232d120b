#version 450 core
#extension GL_GOOGLE_include_directive : enable
// sky: the atmosphere as the camera sees it, in physical units. In-scattering from the sky-view
// LUT (SKY_PER_PIXEL_MARCH 0) or from a per-pixel march fed by the transmittance and
// multiple-scattering LUTs (1: cameras above the atmosphere, or as a quality level); plus the
// Lambertian ground lit by the sun and the sky irradiance LUT, and the sun disc with limb
// darkening (Hestroffer & Magnan 1998: I(mu)/I(1) = mu^a, a(lambda) = -0.023 + 0.292/lambda[um]),
// normalised so the disc's irradiance is the atmosphere's solar irradiance.
// With opaque geometry (SKY_OPAQUE 1: the demo terrain or a host's colour + depth), pixels whose
// depth is not the far plane show the surface's radiance through the atmosphere in front of it:
// from the aerial-perspective froxels, or with SKY_PER_PIXEL_MARCH by marching to the surface.
// The pass then composites in place into the target that holds the surface's radiance: all of
// the above is linear in it, L = L_surface A + B, so it writes B and A (dual-source blending,
// dst = src0 + dst src1; A = 0 where the depth is empty).
// With clouds (SKY_CLOUDS 1) the cloud target (L_c, T_c, cloud distance t_c from cloud_march)
// is composited as L = L_behind T_c + AP(L_c) with AP(L_c) = T_atm(0, t_c) L_c + (1 - T_c) L_in(0, t_c)
// (docs/clouds.md section 6): the atmosphere in front of the clouds is not hidden by them.
// The clouds also shadow the ground: its direct sun term is multiplied by the clouds'
// transmittance towards the sun at the ground point (cloud_ground_shadow.glsl).
#ifndef SKY_PER_PIXEL_MARCH
#define SKY_PER_PIXEL_MARCH 0
#endif
#ifndef SKY_OPAQUE
#define SKY_OPAQUE 0
#endif
#ifndef SKY_CLOUDS
#define SKY_CLOUDS 0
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
#include "scattering_march.glsl"
#include "sky_view_lookup.glsl"
#if SKY_OPAQUE || (SKY_CLOUDS && !SKY_PER_PIXEL_MARCH)
#include "aerial_perspective_lookup.glsl"
#endif
#if SKY_OPAQUE
layout(binding = UNIT_DEPTH) uniform sampler2D scene_depth;
#endif

#if SKY_CLOUDS
layout(binding = UNIT_CLOUD_LAYER) uniform sampler2D cloud_layer;
layout(binding = UNIT_CLOUD_DISTANCE) uniform sampler2D cloud_distance;
#include "../contract/cloud_block.glsl"
#include "../clouds/cloud_density.glsl"
#include "../clouds/cloud_phase.glsl"
#include "../clouds/cloud_shell.glsl"
#include "../clouds/cloud_march.glsl"
#include "../clouds/cloud_ground_shadow.glsl"
#endif

layout(binding = UNIT_IRRADIANCE) uniform sampler2D irradiance_lut;
#include "../contract/passes/sky.glsl"
layout(location = 0, index = 0) out vec4 out_radiance;
#if SKY_OPAQUE
layout(location = 0, index = 1) out vec4 out_surface_weight;  // A: what the surface's radiance is multiplied by
#endif
layout(location = 0) flat in vec3 sun_log_t_lower;  // sky.vert
layout(location = 1) flat in vec3 sun_log_t_upper;
layout(location = 2) flat in vec2 sun_mu_edges;

const vec3 LIMB_DARKENING_EXPONENT = vec3(-0.023) + 0.292 / vec3(0.680, 0.550, 0.440);

vec3 skyIrradiance(float h, float mu_s) {
  const vec2 uv = irradianceUvFromHMuS(atmosphere.bottom_radius, atmosphere.top_radius, h, mu_s,
                                       vec2(textureSize(irradiance_lut, 0)));
  return exp(textureLod(irradiance_lut, uv, 0.0).rgb);  // the LUT holds ln E (irradiance_lut.comp)
}

// Radiance of the sun disc towards d (0 outside the disc), before atmospheric transmittance.
vec3 sunDisc(vec3 d, vec3 s) {
  const float alpha = atmosphere.sun_angular_radius;
  const float cos_a = dot(d, s);
  if (cos_a < cos(alpha)) return vec3(0.0);
  // Angle from the disc centre by the stable form 2 asin(|d - s| / 2).
  const float a = 2.0 * asin(min(0.5 * length(d - s), 1.0));
  const float mu_limb = sqrt(max(1.0 - (a / alpha) * (a / alpha), 0.0));
  const vec3 k = LIMB_DARKENING_EXPONENT;
  // int_disc mu^k dOmega = pi alpha^2 * 2 / (k + 2) (small disc).
  return atmosphere.solar_irradiance.rgb * (k + 2.0) / (2.0 * PI * alpha * alpha) * pow(vec3(mu_limb), k);
}

#if SKY_CLOUDS
// The clouds' transmittance towards the sun at the ground point the pixel's ray ends on, at
// distance t_ground from the camera (0 where the planet hides the sun, mu_g <= 0: no direct term
// to shadow, no light march).
float groundCloudTransmittance(vec3 d, float t_ground, vec3 s, float mu_g) {
  if (mu_g <= 0.0) return 1.0;
  const vec3 p = vec3(0.0, 0.0, view.camera_altitude) + t_ground * d;  // world frame, on the ground
  return cloudSunTransmittance(p, 0.0, s);
}
#endif

// The camera's transmittance to the top towards a sun-disc pixel whose view cosine is mu.
vec3 sunViewTransmittance(float mu) {
  const float span = sun_mu_edges.y - sun_mu_edges.x;
  const float f = span > 0.0 ? clamp((mu - sun_mu_edges.x) / span, 0.0, 1.0) : 1.0;
  return exp(mix(sun_log_t_lower, sun_log_t_upper, f));
}

void main() {
  const vec2 frag = gl_FragCoord.xy - view.viewport_origin;
  const vec2 screen_uv = frag / view.viewport;
  const vec3 d = viewDirection(frag);
  const vec3 s = view.sun_direction.xyz;
  const float R = atmosphere.bottom_radius, Rt = atmosphere.top_radius;
  const float H_top = Rt - R;
  float h0 = view.camera_altitude;
  float r0 = R + h0;
  vec3 o = vec3(0.0, 0.0, r0);
  float mu = d.z;

#if SKY_CLOUDS
  // The cloud target may be smaller (resolution_scale): bilinear at this pixel's centre.
  const vec4 cloud = textureLod(cloud_layer, screen_uv, 0.0);
  const float t_cloud = textureLod(cloud_distance, screen_uv, 0.0).r;
#endif
  float t_surface = -1.0;  // distance to opaque geometry, -1 if none
  vec3 surface_weight = vec3(0.0);  // A of L = L_surface A + B
#if SKY_OPAQUE
  {
    const float depth = texelFetch(scene_depth, ivec2(gl_FragCoord.xy), 0).r;
    if (depthHasGeometry(depth)) {
      t_surface = distanceFromDepth(frag, depth);
#if !SKY_PER_PIXEL_MARCH
      // B = L_in(0, t), A = T(0, t) from the froxels.
      vec3 L = applyAerialPerspective(vec3(0.0), screen_uv, t_surface, params.aerial_max_distance);
      surface_weight = applyAerialPerspective(vec3(1.0), screen_uv, t_surface, params.aerial_max_distance) - L;
#if SKY_CLOUDS
      // Froxel AP at the cloud distance: AP(L_c) - T_c L_in(0, t_c) = T L_c + (1 - T_c) L_in.
      if (cloud.a < 1.0) {
        L = L * cloud.a + applyAerialPerspective(cloud.rgb, screen_uv, t_cloud, params.aerial_max_distance) -
            cloud.a * applyAerialPerspective(vec3(0.0), screen_uv, t_cloud, params.aerial_max_distance);
        surface_weight *= cloud.a;
      }
#endif
      out_radiance = vec4(L, 1.0);
      out_surface_weight = vec4(surface_weight, 1.0);
      return;
#endif
    }
  }
#endif

  bool in_atmosphere = true;
  float t_entry = 0.0;
  if (h0 > H_top) {
    if (!enterAtmosphereFromAbove(vec3(0.0, 0.0, 1.0), r0, d, Rt, o, mu, t_entry)) in_atmosphere = false;
    else {
      r0 = Rt;
      h0 = H_top;
    }
  }

  vec3 radiance = vec3(0.0);
#if SKY_CLOUDS && !SKY_PER_PIXEL_MARCH
  vec3 sky_view_radiance = vec3(0.0);  // the LUT's value: in-scattering (and the ground behind it)
#endif
  vec3 transmittance = vec3(1.0);
  bool hits_ground = false;
  float D = 0.0;
  if (in_atmosphere) {
#if SKY_PER_PIXEL_MARCH
    D = viewRayLength(r0, h0, mu, hits_ground);
    if (t_surface >= 0.0 && t_surface - t_entry < D) {  // the march ends on the opaque surface
      D = max(t_surface - t_entry, 0.0);
      hits_ground = false;
    }
    const MarchResult m = marchScattering(o, h0, d, s, D, params.march_steps, t_entry > 0.0 && hits_ground);
    radiance = m.radiance;
    transmittance = m.transmittance;
#else
    // The LUT holds the ground too (sky_view_lut.comp); below the horizon's cosine the ray ends
    // on the planet and no sun disc shows.
    hits_ground = mu < -sqrt(max(1.0 - (R / r0) * (R / r0), 0.0));
    radiance = lookupSkyView(d);
#if SKY_CLOUDS
    sky_view_radiance = radiance;
    // The LUT's ground is lit by the whole sun: take the clouds' shadow off it per pixel. Clamped
    // at 0: the LUT is interpolated in direction, the loss is exact at the pixel (at the horizon
    // the two can differ by more than the remaining sky and ground).
    // The loss is T_view rho / pi E_sun T_sun(mu_g) mu_g (1 - T_cloud): the direct sun term of
    // L_ground = rho / pi (E_sun T_sun max(mu_g, 0) + E_sky) seen through the view ray. E_sky is
    // left unshadowed (docs/clouds.md section 6: the clouds' dimming of the sky dome is not modelled).
    // Not behind an opaque cloud (T_c = 0 hides the ground: the composite multiplies it by T_c).
    const float D_ground = hits_ground && cloud.a > 0.0 ? distanceToGround(r0, mu, h0, R) : -1.0;
    if (D_ground >= 0.0) {
      const float mu_g = dot(normalize(o + D_ground * d), s);
      const float T_cloud = groundCloudTransmittance(d, t_entry + D_ground, s, mu_g);
      if (T_cloud < 1.0) {
        const vec3 direct = atmosphere.solar_irradiance.rgb * lookupSunIrradiance(R, mu_g);
        radiance = max(radiance - lookupTransmittanceAlong(r0, mu, D_ground, true) * atmosphere.ground_albedo.rgb /
                                      PI * direct * (1.0 - T_cloud), vec3(0.0));
      }
    }
#endif
    if (!hits_ground && params.draw_sun_disc != 0) radiance += sunViewTransmittance(d.z) * sunDisc(d, s);
#endif
  }
#if SKY_PER_PIXEL_MARCH
  const vec3 inscatter = radiance;  // L_in(0, D), before the surface, ground or sun behind it
  if (t_surface >= 0.0) {
    surface_weight = transmittance;
  } else if (hits_ground) {
    const vec3 n = normalize(o + D * d);
    const float mu_g = dot(n, s);
#if SKY_CLOUDS
    // The clouds' shadow (none to compute behind an opaque cloud: the composite multiplies the
    // ground by T_c = 0).
    const float T_cloud = cloud.a > 0.0 ? groundCloudTransmittance(d, t_entry + D, s, mu_g) : 1.0;
#else
    const float T_cloud = 1.0;
#endif
    const vec3 E = atmosphere.solar_irradiance.rgb * lookupSunIrradiance(R, mu_g) * T_cloud +
                   skyIrradiance(0.0, mu_g);
    radiance += transmittance * atmosphere.ground_albedo.rgb / PI * E;
  } else if (params.draw_sun_disc != 0) {
    radiance += transmittance * sunDisc(d, s);
  }
#endif
#if SKY_CLOUDS
  if (cloud.a < 1.0 && in_atmosphere) {
    // L = L_behind T_c + T(0, t_c) L_c + (1 - T_c) L_in(0, t_c): the atmosphere in front of the
    // clouds stays in front of them.
    const float t = clamp(t_cloud - t_entry, 0.0, D > 0.0 ? D : viewRayLength(r0, h0, mu, hits_ground));
#if SKY_PER_PIXEL_MARCH
    // T from the transmittance LUT; the in-scattering in front, the ray's split in proportion
    // to extinction, L_in(0, t) = L_in(0, D) (1 - T(0, t)) / (1 - T(0, D)) (exact for a
    // homogeneous ray).
    const vec3 T_front = lookupTransmittanceAlong(r0, mu, t, hits_ground);
    const vec3 L_front = inscatter * clamp((1.0 - T_front) / max(1.0 - transmittance, vec3(1e-6)), 0.0, 1.0);
    radiance = radiance * cloud.a + (1.0 - cloud.a) * L_front + T_front * cloud.rgb;
    surface_weight *= cloud.a;
#else
    const vec2 uv = screen_uv;
    if (t <= params.aerial_max_distance) {
      // The froxels: AP(L_c) - T_c L_in(0, t) = T(0, t) L_c + (1 - T_c) L_in(0, t).
      radiance = radiance * cloud.a + applyAerialPerspective(cloud.rgb, uv, t, params.aerial_max_distance) -
                 cloud.a * applyAerialPerspective(vec3(0.0), uv, t, params.aerial_max_distance);
    } else {
      // Beyond the last slice D_a: the froxels up to D_a, then the rest of the sky-view LUT's
      // in-scattering split in proportion to extinction between D_a and the ray's end.
      const float D_end = viewRayLength(r0, h0, mu, hits_ground);
      const vec3 T_front = lookupTransmittanceAlong(r0, mu, t, hits_ground);
      const vec3 T_a = lookupTransmittanceAlong(r0, mu, params.aerial_max_distance, hits_ground);
      const vec3 T_end = lookupTransmittanceAlong(r0, mu, D_end, hits_ground);
      const vec3 L_a = applyAerialPerspective(vec3(0.0), uv, params.aerial_max_distance, params.aerial_max_distance);
      const vec3 f = clamp((T_a - T_front) / max(T_a - T_end, vec3(1e-6)), 0.0, 1.0);
      const vec3 L_front = L_a + max(sky_view_radiance - L_a, vec3(0.0)) * f;
      radiance = radiance * cloud.a + (1.0 - cloud.a) * L_front + T_front * cloud.rgb;
    }
#endif
  }
#endif
  out_radiance = vec4(radiance, 1.0);
#if SKY_OPAQUE
  out_surface_weight = vec4(surface_weight, 1.0);
#endif
}
