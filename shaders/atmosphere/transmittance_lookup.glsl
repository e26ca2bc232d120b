// Lookups in the transmittance LUT. Needs contract/bindings.glsl, contract/atmosphere_block.glsl, lut_mapping.glsl.
// All LUT lookups use textureLod(.., 0): the LUTs have one level, and implicit derivatives cost
// a fragment shader (on llvmpipe notably) for nothing.
layout(binding = UNIT_TRANSMITTANCE) uniform sampler2D transmittance_lut;

// T from radius r along mu to the top (the ray must not hit the ground).
vec3 lookupTransmittanceToTop(float r, float mu) {
  const vec2 uv = transmittanceUvFromRMu(atmosphere.bottom_radius, atmosphere.top_radius, r, mu,
                                         vec2(textureSize(transmittance_lut, 0)));
  return textureLod(transmittance_lut, uv, 0.0).rgb;
}

// Transmittance to the sun averaged over its disc, with the planet hiding part of the disc near
// the horizon (Bruneton 2017, GetTransmittanceToSun): the visible fraction ramps linearly in
// mu_s across +-sin(theta_h) alpha around the horizon's cosine.
vec3 lookupSunTransmittance(float r, float mu_s) {
  const float sin_h = atmosphere.bottom_radius / r;
  const float cos_h = -sqrt(max(1.0 - sin_h * sin_h, 0.0));
  const float half_width = sin_h * atmosphere.sun_angular_radius;
  const float visible = clamp((mu_s - cos_h + half_width) / (2.0 * half_width), 0.0, 1.0);
  if (visible == 0.0) return vec3(0.0);
  return lookupTransmittanceToTop(r, max(mu_s, cos_h)) * visible;
}

// Transmittance between the ray start (radius r, cosine mu) and the point at distance d, from
// ratios of LUT values (Bruneton 2017, GetTransmittance). Rays towards the ground use the
// reversed direction, whose rays to the top do not hit the ground.
vec3 lookupTransmittanceAlong(float r, float mu, float d, bool ray_hits_ground) {
  const float r_d = clamp(sqrt(d * d + 2.0 * r * mu * d + r * r), atmosphere.bottom_radius, atmosphere.top_radius);
  const float mu_d = clamp((r * mu + d) / r_d, -1.0, 1.0);
  if (ray_hits_ground) {
    return min(lookupTransmittanceToTop(r_d, -mu_d) / max(lookupTransmittanceToTop(r, -mu), vec3(1e-30)), vec3(1.0));
  }
  return min(lookupTransmittanceToTop(r, mu) / max(lookupTransmittanceToTop(r_d, mu_d), vec3(1e-30)), vec3(1.0));
}
