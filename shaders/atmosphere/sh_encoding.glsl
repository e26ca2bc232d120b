// How the directional multiple-scattering LUTs store their 10 SH coefficients per texel
// (directional_ms_lut.comp, directional_ms_tail.comp; read by sh_source.glsl): layer 0 holds
// ln c_0, layers k = 1..9 the ratios c_k / c_0. Filtered bilinearly, c_0 is then interpolated
// geometrically (exact for an exponential) and the field's shape linearly. Into the planet's
// shadow the field falls by about e per degree of the sun's depth, and linear interpolation of
// c_k across a texel overestimated it by tens of percent (the reference solver interpolates
// geometrically there for the same reason). c_0 = integral L Y_0 >= 0; at night (c_0 below
// SH_MIN_C0) ln c_0 is floored and the ratios are 0.
const float SH_MIN_C0 = 1e-35;

vec3 shEncodeC0(vec3 c0) { return log(max(c0, vec3(SH_MIN_C0))); }
vec3 shEncodeRatio(vec3 ck, vec3 c0) {
  return mix(ck / max(c0, vec3(SH_MIN_C0)), vec3(0.0), lessThanEqual(c0, vec3(SH_MIN_C0)));
}
vec3 shDecodeC0(vec3 stored) { return exp(stored); }
