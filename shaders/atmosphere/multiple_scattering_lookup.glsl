// Lookup of the multiple-scattering LUT: Psi(h, mu_s) per unit solar irradiance.
// Needs bindings.glsl, atmosphere_params.glsl, lut_mapping.glsl.
layout(binding = UNIT_MULTIPLE_SCATTERING) uniform sampler2D multiple_scattering_lut;

vec3 lookupMultipleScattering(float h, float mu_s) {
  const vec2 uv = multipleScatteringUvFromHMuS(atmosphere.bottom_radius, atmosphere.top_radius, h, mu_s,
                                               vec2(textureSize(multiple_scattering_lut, 0)));
  return texture(multiple_scattering_lut, uv).rgb;
}
