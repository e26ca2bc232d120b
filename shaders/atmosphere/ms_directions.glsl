// The directions of the directional multiple-scattering LUT, written once for its bake
// (directional_ms_lut.comp), the Mie table's kernel (directional_ms_mie_kernel.comp) and the
// table's lookup (multiple_scattering_lookup.glsl). Directions are in the local frame of a point at
// radius r: cos(theta) against the up direction, azimuth phi from the sun's azimuth on [0, pi]
// (the field is even in phi). Needs common/constants.glsl.
#include "../common/gauss_legendre.glsl"
#include "../contract/lut_shapes.glsl"

// cos of the horizon's direction seen from radius r over a planet of radius Rg.
float msHorizonCosine(float Rg, float r) { return -sqrt(max((r - Rg) * (r + Rg), 0.0)) / r; }

// Field directions the bake marches: cos(theta) by 8 Gauss-Legendre points per panel, `panels`
// panels on each side of the horizon's cosine mu_h (the field jumps there, from sky to ground):
// cos(theta) = mu_h -+ span v^2 with v = (1 + x) / 2, dense at the horizon. Seen from a point in
// the planet's shadow the light comes from the lit atmosphere just above and below the sunward
// horizon, a band of a few degrees that plain Gauss-Legendre in cos(theta) resolved poorly (its
// order-1 field was 0.3-1.6x off per channel 6-16 deg into the shadow). Node 0 .. 16 panels - 1:
// below the horizon, then above. Returns (cos(theta), its weight in d cos(theta)).
vec2 msCosineNode(int node, int panels, float mu_h) {
  const int side = node / (8 * panels);
  const int gl = node % 8, panel = (node / 8) % panels;
  const float xg = (float(panel) + 0.5 * (1.0 + (gl < 4 ? -GL8_NODE[3 - gl] : GL8_NODE[gl - 4]))) / float(panels) * 2.0 - 1.0;
  const float wg = (gl < 4 ? GL8_WEIGHT[3 - gl] : GL8_WEIGHT[gl - 4]) / float(panels);
  const float v = 0.5 * (1.0 + xg);
  const float span = side == 0 ? 1.0 + mu_h : 1.0 - mu_h;
  const float cos_t = side == 0 ? mu_h - span * v * v : mu_h + span * v * v;
  return vec2(cos_t, span * v * wg);
}

// Field azimuths: n_phi midpoints on [0, pi].
float msAzimuthNode(int j, int n_phi) { return PI * (float(j) + 0.5) / float(n_phi); }

// The Mie table (multiple_scattering_mie_lut): per (h, mu_s) texel, ln J_M on MIE_TABLE_COS x
// MIE_TABLE_PHI view directions, layer = i * MIE_TABLE_PHI + j. cos(theta): half the rows on
// each side of the horizon, equally spaced in cos(theta) from it, mu_h -+ span u with u on [0, 1],
// both halves ending on the horizon itself (J_M is continuous there). Rows crowded at the horizon
// (mu_h -+ span u^2, as the field's nodes) left the mid sky coarse: the mars preset at sun 60 deg
// was 0.49 / 5.72 / 10.5% off with them against 0.24 / 3.45 / 6.75% with equal steps at 16 rows,
// the earth's twilight the same either way (docs/atmosphere.md). phi: equal steps on [0, pi],
// both ends included. MIE_TABLE_MODES caps the azimuthal Fourier modes the bake keeps of the
// marched field (it keeps min(n_phi, the cap)).
// Sizes: contract/lut_shapes.glsl.
const int MIE_HALF = MIE_TABLE_COS / 2;

float mieTableCosine(int i, float mu_h) {
  if (i < MIE_HALF) {
    const float u = float(MIE_HALF - 1 - i) / float(MIE_HALF - 1);
    return mu_h - (1.0 + mu_h) * u;
  }
  const float u = float(i - MIE_HALF) / float(MIE_HALF - 1);
  return mu_h + (1.0 - mu_h) * u;
}
float mieTableAzimuth(int j) { return PI * float(j) / float(MIE_TABLE_PHI - 1); }

// Continuous (row, column) of direction (cos_t, phi): the row within its half of the horizon.
vec2 mieTableIndex(float cos_t, float phi, float mu_h) {
  const float n = float(MIE_HALF - 1);
  const float row = cos_t < mu_h ? n - n * clamp((mu_h - cos_t) / max(1.0 + mu_h, 1e-20), 0.0, 1.0)
                                 : float(MIE_HALF) + n * clamp((cos_t - mu_h) / max(1.0 - mu_h, 1e-20), 0.0, 1.0);
  return vec2(row, clamp(phi / PI, 0.0, 1.0) * float(MIE_TABLE_PHI - 1));
}

// J_M towards a direction, per unit sigma_s of the component, from a table stored as ln J_M:
// bilinear in (h, mu_s) (the sampler, at uv) and in the view rows and azimuths, all on ln J_M.
// mu_h: the horizon's cosine at the point; coord = (cos theta, component towards the sun's
// azimuth, sin^2 theta) as sh_source.glsl's shCoordinates gives it.
vec3 mieTableSource(sampler2DArray table, vec2 uv, float mu_h, vec3 coord) {
  const float across = sqrt(max(coord.z - coord.y * coord.y, 0.0));  // across the sun's azimuth
  const vec2 at = mieTableIndex(coord.x, atan(across, coord.y), mu_h);
  // Rows interpolate within their half of the horizon (both halves hold the horizon's row).
  const int lo = at.x < float(MIE_HALF) ? 0 : MIE_HALF;
  const int i0 = min(int(at.x), lo + MIE_HALF - 2), j0 = min(int(at.y), MIE_TABLE_PHI - 2);
  const float fi = at.x - float(i0), fj = at.y - float(j0);
  const int layer = i0 * MIE_TABLE_PHI + j0;
  const vec3 v00 = textureLod(table, vec3(uv, float(layer)), 0.0).rgb;
  const vec3 v01 = textureLod(table, vec3(uv, float(layer + 1)), 0.0).rgb;
  const vec3 v10 = textureLod(table, vec3(uv, float(layer + MIE_TABLE_PHI)), 0.0).rgb;
  const vec3 v11 = textureLod(table, vec3(uv, float(layer + MIE_TABLE_PHI + 1)), 0.0).rgb;
  return exp(mix(mix(v00, v01, fj), mix(v10, v11, fj), fi));
}
