// The multiple-scattering source (orders >= 2) at a point of a view ray, per unit solar
// irradiance, from the multiple-scattering LUT of the planned model:
//   SKY_MS_DIRECTIONAL 0: Hillaire 2020, isotropic: sigma_s(x) Psi(h, mu_s)
//   SKY_MS_DIRECTIONAL 1: directional_ms_lut.comp: the SH of the radiance of all orders >= 1
//                         arriving at the point, scattered towards the viewer by Funk-Hecke;
//                         the Mie table's component (atmosphere.mie_table_component) from its
//                         table of ln J_M over view directions instead (ms_directions.glsl): its
//                         phase is too narrow for degree-3 SH in the planet's shadow, where the
//                         field is a band of glow at the sunward horizon (docs/atmosphere.md).
// Needs common/constants.glsl, common/gauss_legendre.glsl, contract/bindings.glsl,
// contract/atmosphere_block.glsl, medium.glsl, lut_mapping.glsl, sh_basis.glsl, sh_source.glsl.
#ifndef SKY_MS_DIRECTIONAL
#define SKY_MS_DIRECTIONAL 0
#endif

#if SKY_MS_DIRECTIONAL
#include "ms_directions.glsl"
layout(binding = UNIT_MULTIPLE_SCATTERING) uniform sampler2DArray multiple_scattering_lut;
layout(binding = UNIT_MULTIPLE_SCATTERING_MIE) uniform sampler2DArray multiple_scattering_mie_lut;

#else
layout(binding = UNIT_MULTIPLE_SCATTERING) uniform sampler2D multiple_scattering_lut;
#endif

// p: planet-centred point at radius r, altitude h; d: the viewer's look direction; s: sun.
vec3 multipleScatteringSource(vec3 p, float r, float h, float mu_s, vec3 d, vec3 s) {
  const vec2 uv = multipleScatteringUvFromHMuS(atmosphere.bottom_radius, atmosphere.top_radius, h, mu_s,
                                               vec2(textureSize(multiple_scattering_lut, 0).xy));
#if SKY_MS_DIRECTIONAL
  const vec3 coord = shCoordinates(p, r, mu_s, d, s);
  const int mie = atmosphere.mie_table_component;
  vec3 source = shSource(multiple_scattering_lut, uv, h, coord, mie);
  if (mie >= 0) {
    const MediumComponent c = atmosphere.components[mie];
    const float mu_h = msHorizonCosine(atmosphere.bottom_radius, r);
    source += componentDensity(c, h) * c.sigma_s.rgb * mieTableSource(multiple_scattering_mie_lut, uv, mu_h, coord);
  }
  return source;
#else
  vec3 sigma_s = vec3(0.0);
  for (int i = 0; i < MAX_COMPONENTS; ++i) {
    if (i < atmosphere.component_count) {
      sigma_s += componentDensity(atmosphere.components[i], h) * atmosphere.components[i].sigma_s.rgb;
    }
  }
  return sigma_s * textureLod(multiple_scattering_lut, uv, 0.0).rgb;
#endif
}
