// Scattering of an SH-represented radiance field (sh_basis.glsl) towards a viewer: with the field
// L(w) = sum_k c_k Y_k(w) (w: look direction, in the local frame at the point), the source
//   J(d) = sum_i rho_i sigma_s,i int p_i(d . w) L(w) dw = sum_i rho_i sigma_s,i sum_l lambda_i,l B_l(d),
//   B_l(d) = sum_{k in band l} c_k Y_k(d)   (Funk-Hecke; lambda_i,l = phase_moments[l]).
// And the irradiance on a horizontal plane from the same field, by the clamped-cosine factors
// A_l = (pi, 2 pi / 3, pi / 4, 0) (Ramamoorthi & Hanrahan 2001) at the up direction.
// Needs contract/atmosphere_block.glsl, medium.glsl, sh_basis.glsl; the LUTs are stored as
// sh_encoding.glsl says (included here).
#include "sh_encoding.glsl"

// Local frame at planet-centred point p (radius r) with the sun s at cosine mu_s: z = up, x
// towards the sun's azimuth (any horizontal axis when the sun is at the zenith or nadir, where the
// field is axially symmetric and the m > 0 terms vanish). Returns (x, a, s2) of direction d.
vec3 shCoordinates(vec3 p, float r, float mu_s, vec3 d, vec3 s) {
  const vec3 n = p / r;
  const vec3 tangent = s - mu_s * n;
  const float tl = length(tangent);
  const float x = dot(d, n);
  const float a = tl > 1e-4 ? dot(d, tangent) / tl : 0.0;
  return vec3(x, a, max(1.0 - x * x, 0.0));
}

// `skip`: a component left out (the Mie table's, multiple_scattering_lookup.glsl), or -1.
vec3 shSource(sampler2DArray field, vec2 uv, float h, vec3 coord, int skip) {
  // sh_encoding.glsl: layer 0 = ln c_0, layer k = c_k / c_0; B_l = c_0 sum_{k in l} (c_k / c_0) Y_k.
  const vec3 c0 = shDecodeC0(textureLod(field, vec3(uv, 0.0), 0.0).rgb);
  vec3 band[4] = vec3[4](vec3(shBasis(0, coord.x, coord.y, coord.z)), vec3(0.0), vec3(0.0), vec3(0.0));
  for (int k = 1; k < 10; ++k) {
    band[shBand(k)] += textureLod(field, vec3(uv, float(k)), 0.0).rgb * shBasis(k, coord.x, coord.y, coord.z);
  }
  for (int l = 0; l < 4; ++l) band[l] *= c0;
  vec3 source = vec3(0.0);
  for (int i = 0; i < MAX_COMPONENTS; ++i) {
    if (i < atmosphere.component_count && i != skip) {
      const MediumComponent c = atmosphere.components[i];
      const vec4 lam = c.phase_moments;
      source += componentDensity(c, h) * c.sigma_s.rgb *
                (lam.x * band[0] + lam.y * band[1] + lam.z * band[2] + lam.w * band[3]);
    }
  }
  // A truncated expansion can ring below zero where the field is near 0 (night side).
  return max(source, vec3(0.0));
}

vec3 shIrradianceUp(sampler2DArray field, vec2 uv) {
  // Y_k(up) for the m = 0 terms: k = 0, 1, 3 (k = 6 has A_3 = 0); stored as sh_encoding.glsl says.
  const vec3 c0 = shDecodeC0(textureLod(field, vec3(uv, 0.0), 0.0).rgb);
  return c0 * max(3.14159265358979 * 0.28209479177387814 +
                  2.0943951023931953 * 0.4886025119029199 * textureLod(field, vec3(uv, 1.0), 0.0).rgb +
                  0.7853981633974483 * 0.6307831305050401 * textureLod(field, vec3(uv, 3.0), 0.0).rgb, vec3(0.0));
}
