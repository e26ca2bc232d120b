// Density profiles and coefficients of the atmosphere's components at altitude h (m).
// sigma_t(h) = sum_i rho_i(h) (sigma_s,i + sigma_a,i): components add linearly.

float componentDensity(MediumComponent c, float h) {
  if (c.kind.x == PROFILE_EXPONENTIAL) return exp(-h / c.profile.x);
  if (c.kind.x == PROFILE_LAYERS) {
    // Piecewise linear through the breakpoints, 0 outside them (the ozone tent: 10/25/40 km).
    // Unused breakpoints repeat the last one, so a constant 3-segment scan covers 2-4 points.
    if (h <= c.layer_altitude[0] || h >= c.layer_altitude[c.kind.z - 1]) return 0.0;
    float rho = 0.0;
    for (int i = 1; i < 4; ++i) {
      const float lo = c.layer_altitude[i - 1], hi = c.layer_altitude[i];
      if (h > lo && h <= hi) rho = mix(c.layer_density[i - 1], c.layer_density[i], (h - lo) / (hi - lo));
    }
    return rho;
  }
  return 1.0;  // PROFILE_CONSTANT
}

// Component loops have the constant trip count MAX_COMPONENTS so the compiler unrolls them:
// llvmpipe caps the loop iterations of one shader invocation at 65535 in total, and the
// per-sample loops must not spend that budget (see docs/llvmpipe.md).
const int MAX_COMPONENTS = 4;

vec3 extinctionAt(float h) {
  vec3 sigma_t = vec3(0.0);
  for (int i = 0; i < MAX_COMPONENTS; ++i) {
    if (i < atmosphere.component_count) {
      const MediumComponent c = atmosphere.components[i];
      sigma_t += componentDensity(c, h) * (c.sigma_s.rgb + c.sigma_a.rgb);
    }
  }
  return sigma_t;
}
