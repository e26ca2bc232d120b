// In-scattering along a view ray, fed by the LUTs: single scattering with the true phase
// functions and the sun's transmittance from the transmittance LUT, plus the multiple-scattering
// source J_ms of the planned model (multiple_scattering_lookup.glsl):
//   L = int_0^D T(0,t) E [ sum_i rho_i sigma_s,i p_i(nu) T_sun(t) + J_ms(t, d) ] dt
// Steps dense near the camera, cut at the planet's shadow (marchScattering), or uniform
// (marchSegment, the froxels), each integrated with the energy-conserving form
// T (1 - exp(-sigma_t dt)) / sigma_t.
// Needs constants, ray_sphere, atmosphere_params, medium, phase, lut_mapping,
// transmittance_lookup, multiple_scattering_lookup; includes planet_shadow.glsl.
//
// SCATTERING_CLOUD_SHADOWS 1 (clouds.quality.shadow_atmosphere, aerial_perspective_lut.comp):
// the single-scattering sun term of each sample is multiplied by the clouds' transmittance
// towards the sun, scatteringCloudShadow(p, s) with p in the world frame (origin on the ground
// below the camera), which the includer defines: crepuscular rays. The multiple-scattering source
// is left unshadowed (it comes from the whole sky, which the shadow map does not describe).
#ifndef SCATTERING_CLOUD_SHADOWS
#define SCATTERING_CLOUD_SHADOWS 0
#endif

#include "planet_shadow.glsl"

struct MarchResult {
  vec3 radiance;       // W m^-2 sr^-1 nm^-1
  vec3 transmittance;  // over [0, D]
};

// (1 - exp(-x)) / sigma_t with its series below x = 1e-3.
vec3 energyConservingStep(vec3 sigma_t, float dt) {
  const vec3 x = sigma_t * dt;
  const vec3 series = dt * (1.0 - x * (0.5 - x / 6.0));
  return mix((1.0 - exp(-x)) / max(sigma_t, vec3(1e-30)), series, lessThan(x, vec3(1e-3)));
}

// In-scattering sample at distance t along the ray (o, h0, d) with r0 = |o|, mu = cos(o, d):
// returns the source E [sum_i rho_i sigma_s,i p_i(nu) T_sun + J_ms] and sigma_t there.
vec3 scatteringSourceAt(vec3 o, float r0, float h0, float mu, vec3 d, vec3 s, float t, out vec3 sigma_t) {
  const float R = atmosphere.bottom_radius;
  const float b = t * (2.0 * r0 * mu + t);
  const float r = sqrt(max(r0 * r0 + b, 0.0));
  const float h = (h0 * (r0 + R) + b) / (r + R);
  const float mu_s = dot(o + t * d, s) / r;
  const float nu = dot(d, s);
  vec3 single = vec3(0.0);
  sigma_t = vec3(0.0);
  for (int k = 0; k < MAX_COMPONENTS; ++k) {
    if (k < atmosphere.component_count) {
      const MediumComponent c = atmosphere.components[k];
      const float rho = componentDensity(c, h);
      sigma_t += rho * (c.sigma_s.rgb + c.sigma_a.rgb);
      single += rho * c.sigma_s.rgb * componentPhase(c, nu);
    }
  }
#if SCATTERING_CLOUD_SHADOWS
  single *= scatteringCloudShadow(vec3(0.0, 0.0, h0) + t * d, s);
#endif
  return atmosphere.solar_irradiance.rgb *
         (single * lookupSunTransmittance(r, mu_s) + multipleScatteringSource(o + t * d, r, h, mu_s, d, s));
}

// Adds the segment [t0, t1] of the ray to m, in `steps` uniform steps.
void marchSegment(vec3 o, float h0, vec3 d, vec3 s, float t0, float t1, int steps, inout MarchResult m) {
  const float r0 = length(o);
  const float mu = dot(o, d) / r0;
  const float dt = (t1 - t0) / float(steps);
  for (int i = 0; i < steps; ++i) {
    vec3 sigma_t;
    const vec3 source = scatteringSourceAt(o, r0, h0, mu, d, s, t0 + (float(i) + 0.5) * dt, sigma_t);
    m.radiance += m.transmittance * source * energyConservingStep(sigma_t, dt);
    m.transmittance *= exp(-sigma_t * dt);
  }
}

// The ray starts at o (planet-centred, inside the atmosphere, altitude h0) along unit d; s is the
// unit sun direction. Steps over [D (i/N)^2, D ((i+1)/N)^2], dense near the camera, where a ray
// near the ground passes through the densest air; where the ray crosses the edge of the planet's
// shadow, in pieces (planet_shadow.glsl) each dense at its start; each step integrated with the
// energy-conserving form T (1 - exp(-sigma_t dt)) / sigma_t, the source at its interval's centre.
// dense_at_end: each piece dense at its end instead, for a ray that enters from above the
// atmosphere and ends on the ground: its densest air is there, and steps dense at the top left the
// last step 2 D / N long (30 km of a 480 km ray from 100 km towards the twilight ground: -6.4%
// at 680 nm with 32 steps, docs/atmosphere.md).
MarchResult marchScattering(vec3 o, float h0, vec3 d, vec3 s, float D, int steps, bool dense_at_end) {
  const float r0 = length(o);
  const float mu = dot(o, d) / r0;
  MarchResult m;
  m.radiance = vec3(0.0);
  m.transmittance = vec3(1.0);
  const MarchPieces pieces = shadowPieces(o, h0, d, s, D, steps);
  for (int i = 0; i < steps; ++i) {
    float t, dt;
    pieceStep(pieces, i, true, dense_at_end, t, dt);
    vec3 sigma_t;
    const vec3 source = scatteringSourceAt(o, r0, h0, mu, d, s, t, sigma_t);
    m.radiance += m.transmittance * source * energyConservingStep(sigma_t, dt);
    m.transmittance *= exp(-sigma_t * dt);
  }
  return m;
}

// Length of the view ray inside the atmosphere from a camera inside it, and whether it ends on
// the ground.
float viewRayLength(float r0, float h0, float mu, out bool hits_ground) {
  const float t_ground = distanceToGround(r0, mu, h0, atmosphere.bottom_radius);
  hits_ground = t_ground >= 0.0;
  const float H_top = atmosphere.top_radius - atmosphere.bottom_radius;
  return hits_ground ? t_ground : distanceToTopFromInside(r0, mu, h0 - H_top, atmosphere.top_radius);
}
