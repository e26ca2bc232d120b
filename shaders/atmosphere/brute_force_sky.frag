#version 450 core
#extension GL_GOOGLE_include_directive : enable
// brute_force_sky: the baseline the LUT pipeline is measured against. Per pixel, single
// scattering of sunlight by every component plus the sunlight reflected once by the Lambertian
// ground, sun transmittance by a nested march, sun taken as a point at its disc centre:
//   L = int_0^D T(0,t) sum_i rho_i sigma_s,i p_i(nu) E T_sun(t) dt
//       + T(0,D) (albedo/pi) E max(mu_s,0) T_sun(D)   [D on the ground]
// in W m^-2 sr^-1 nm^-1 at the channel wavelengths (680, 550, 440 nm); no sun disc.
#include "../common/constants.glsl"
#include "../common/ray_sphere.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "medium.glsl"
#include "phase.glsl"

layout(location = 0) out vec4 out_radiance;

// Altitude at distance t along a ray from radius r0 (altitude h0) with direction cosine mu:
// r(t)^2 - R^2 = h0 (r0 + R) + t (2 r0 mu + t), divided by r(t) + R; no planet-scale cancellation.
float altitudeAlongRay(float r0, float h0, float mu, float t) {
  const float R = atmosphere.bottom_radius;
  const float b = t * (2.0 * r0 * mu + t);
  const float r = sqrt(max(r0 * r0 + b, 0.0));
  return (h0 * (r0 + R) + b) / (r + R);
}

// Samples t_i = D ((i + 0.5)/N)^2 with widths D (2i + 1)/N^2: denser near the ray's start,
// where looking up from the ground the density is highest.
void quadraticStep(int i, int n, float D, out float t, out float dt) {
  const float fn = float(n);
  t = D * (float(i) + 0.5) * (float(i) + 0.5) / (fn * fn);
  dt = D * (2.0 * float(i) + 1.0) / (fn * fn);
}

// Transmittance from a point (radius r, altitude h) to the top along mu_s; 0 if the ground
// blocks the (point) sun.
vec3 sunTransmittance(float r, float h, float mu_s) {
  if (distanceToGround(r, mu_s, h, atmosphere.bottom_radius) >= 0.0) return vec3(0.0);
  const float H_top = atmosphere.top_radius - atmosphere.bottom_radius;
  const float D = distanceToTopFromInside(r, mu_s, h - H_top, atmosphere.top_radius);
  vec3 tau = vec3(0.0);
  for (int i = 0; i < view.light_steps; ++i) {
    float t, dt;
    quadraticStep(i, view.light_steps, D, t, dt);
    tau += extinctionAt(altitudeAlongRay(r, h, mu_s, t)) * dt;
  }
  return exp(-tau);
}

// (1 - exp(-sigma_t dt)) / sigma_t, with its series below sigma_t dt = 1e-3 (0/0 otherwise).
vec3 stepIntegral(vec3 sigma_t, float dt) {
  const vec3 x = sigma_t * dt;
  const vec3 series = dt * (1.0 - x * (0.5 - x / 6.0));
  return mix((1.0 - exp(-x)) / max(sigma_t, vec3(1e-30)), series, lessThan(x, vec3(1e-3)));
}

void main() {
  const vec3 d = viewDirection(gl_FragCoord.xy - view.viewport_origin);
  const vec3 s = view.sun_direction.xyz;
  const float R = atmosphere.bottom_radius;
  const float H_top = atmosphere.top_radius - R;
  float h0 = view.camera_altitude;
  float r0 = R + h0;
  float mu = d.z;  // the camera sits on the +Z axis, so its local vertical is +Z
  vec3 o = vec3(0.0, 0.0, r0);

  // A camera above the atmosphere starts the march where the ray enters it.
  if (h0 > H_top) {
    float t_in;
    if (!enterAtmosphereFromAbove(vec3(0.0, 0.0, 1.0), r0, d, atmosphere.top_radius, o, mu, t_in)) {
      out_radiance = vec4(0.0, 0.0, 0.0, 1.0);
      return;
    }
    r0 = atmosphere.top_radius;
    h0 = H_top;
  }

  const float t_ground = distanceToGround(r0, mu, h0, R);
  const bool hits_ground = t_ground >= 0.0;
  const float D = hits_ground ? t_ground : distanceToTopFromInside(r0, mu, h0 - H_top, atmosphere.top_radius);
  const float nu = dot(d, s);
  const vec3 E = atmosphere.solar_irradiance.rgb;

  vec3 radiance = vec3(0.0);
  vec3 transmittance = vec3(1.0);
  for (int i = 0; i < view.primary_steps; ++i) {
    float t, dt;
    quadraticStep(i, view.primary_steps, D, t, dt);
    const float h = altitudeAlongRay(r0, h0, mu, t);
    const vec3 p = o + t * d;
    const float r = R + h;
    const float mu_s = dot(p, s) / length(p);
    const vec3 sigma_t = extinctionAt(h);
    const vec3 source = E * scatteringAt(h, nu) * sunTransmittance(r, h, mu_s);
    radiance += transmittance * source * stepIntegral(sigma_t, dt);
    transmittance *= exp(-sigma_t * dt);
  }
  if (hits_ground) {
    const vec3 p = o + D * d;
    const vec3 n = normalize(p);
    const float mu_s = dot(n, s);
    radiance += transmittance * atmosphere.ground_albedo.rgb / PI * E * max(mu_s, 0.0) *
                sunTransmittance(R, 0.0, mu_s);
  }
  out_radiance = vec4(radiance, 1.0);
}
