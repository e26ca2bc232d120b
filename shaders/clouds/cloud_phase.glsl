// Cloud phase functions (sr^-1), nu = cos of the scattering angle (1 forward). Needs
// contract/cloud_block.glsl and constants.glsl. The HG denominator 1 + g^2 - 2 g nu is written as
// (1 - g)^2 + 2 g (1 - nu) so |g| -> 1 at nu = 1 does not cancel (|g| = 0.9999 peaks at ~1.6e7).

float cloudHg(float g, float nu) {
  const float denom = max((1.0 - g) * (1.0 - g) + 2.0 * g * (1.0 - nu), 1e-12);
  return (1.0 - g * g) / (4.0 * PI * denom * sqrt(denom));
}

// Draine 2003: HG (1 + alpha nu^2) / (1 + alpha (1 + 2 g^2) / 3).
float cloudDraine(float g, float alpha, float nu) {
  return cloudHg(g, nu) * (1.0 + alpha * nu * nu) / (1.0 + alpha * (1.0 + 2.0 * g * g) / 3.0);
}

// The scene's phase function with its eccentricities scaled by `g_scale` (Wrenninge's c^i for
// octave i; 1 for single scattering).
//  two_lobe_hg: w HG(g_forward) + (1 - w) HG(g_back);
//  droplet:     Jendersie and d'Eon 2023: (1 - w_d) HG(g_hg) + w_d Draine(g_d, alpha), the fit's
//               parameters at the droplet diameter computed on the CPU (cloud_params.cpp).
float cloudPhase(float nu, float g_scale) {
  nu = clamp(nu, -1.0, 1.0);
  if (clouds.steps.w == CLOUD_PHASE_DROPLET) {
    const vec4 f = clouds.phase_droplet;
    return (1.0 - f.w) * cloudHg(g_scale * f.x, nu) + f.w * cloudDraine(g_scale * f.y, f.z, nu);
  }
  const vec4 p = clouds.phase_hg;
  return p.z * cloudHg(g_scale * p.x, nu) + (1.0 - p.z) * cloudHg(g_scale * p.y, nu);
}
