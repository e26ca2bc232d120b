// Lookups in the transmittance LUT. Needs contract/bindings.glsl, contract/atmosphere_block.glsl, lut_mapping.glsl.
// All LUT lookups use textureLod(.., 0): the LUTs have one level, and implicit derivatives cost
// a fragment shader (on llvmpipe notably) for nothing.
layout(binding = UNIT_TRANSMITTANCE) uniform sampler2D transmittance_lut;
layout(binding = UNIT_SUN_TRANSMITTANCE) uniform sampler2D sun_transmittance_lut;

// Optical depth and T from radius r along mu to the top (the ray must not hit the ground). The
// LUT holds the optical depth: interpolated linearly it follows grazing rays, whose transmittance
// falls by orders of magnitude across a few texels near the horizon (interpolating T there
// overestimated it by up to 12% at 440 nm).
vec3 lookupOpticalDepthToTop(float r, float mu) {
  const vec2 uv = transmittanceUvFromRMu(atmosphere.bottom_radius, atmosphere.top_radius, r, mu,
                                         vec2(textureSize(transmittance_lut, 0)));
  return textureLod(transmittance_lut, uv, 0.0).rgb;
}
vec3 lookupTransmittanceToTop(float r, float mu) { return exp(-lookupOpticalDepthToTop(r, mu)); }

// Transmittance to the sun averaged over its disc, the part of the disc below the horizon
// hidden by the planet: from the sun transmittance LUT (sun_transmittance_lut.comp). Averaging
// the disc matters where its rays graze the planet (twilight): the centre's transmittance with a
// linear visible fraction (Bruneton 2017, GetTransmittanceToSun) was 3% low at the zenith with the
// sun 6 deg below the horizon, up to 40% low towards its horizon.
vec4 lookupSunTexel(float r, float mu_s) {
  const vec2 uv = sunTransmittanceUvFromRMuS(atmosphere.bottom_radius, atmosphere.top_radius,
                                             atmosphere.sun_angular_radius, r, mu_s,
                                             vec2(textureSize(sun_transmittance_lut, 0)));
  return textureLod(sun_transmittance_lut, uv, 0.0);
}
vec3 lookupSunTransmittance(float r, float mu_s) { return exp(-lookupSunTexel(r, mu_s).rgb); }
// The direct irradiance on a horizontal plane per unit solar irradiance, <T max(mu', 0)> over the
// disc: the setting disc's upper part still lights the plane when its centre is below it.
vec3 lookupSunIrradiance(float r, float mu_s) {
  const vec4 t = lookupSunTexel(r, mu_s);
  return exp(-t.rgb) * t.a;
}

// Transmittance between the ray start (radius r, cosine mu) and the point at distance d, from
// ratios of LUT values (Bruneton 2017, GetTransmittance). Rays towards the ground use the
// reversed direction, whose rays to the top do not hit the ground.
vec3 lookupTransmittanceAlong(float r, float mu, float d, bool ray_hits_ground) {
  const float r_d = clamp(sqrt(d * d + 2.0 * r * mu * d + r * r), atmosphere.bottom_radius, atmosphere.top_radius);
  const float mu_d = clamp((r * mu + d) / r_d, -1.0, 1.0);
  if (ray_hits_ground) {
    // Both reversed rays go up; the one from the far point passes the start: tau(r_d, -mu_d) - tau(r, -mu).
    return exp(-max(lookupOpticalDepthToTop(r_d, -mu_d) - lookupOpticalDepthToTop(r, -mu), vec3(0.0)));
  }
  return exp(-max(lookupOpticalDepthToTop(r, mu) - lookupOpticalDepthToTop(r_d, mu_d), vec3(0.0)));
}
