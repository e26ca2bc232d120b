// Phase functions normalised over the sphere (sr^-1); nu = cos of the scattering angle, 1 is
// forward. Clamped so that |g| -> 1 and nu rounding outside [-1,1] stay finite.

// 1 + g^2 - 2 g nu written as (1-g)^2 + 2 g (1-nu): no cancellation at nu = 1, |g| -> 1.
float phaseDenominator(float g, float nu) { return (1.0 - g) * (1.0 - g) + 2.0 * g * (1.0 - nu); }

float rayleighPhase(float nu) { return 3.0 / (16.0 * PI) * (1.0 + nu * nu); }

float henyeyGreensteinPhase(float g, float nu) {
  const float denom = max(phaseDenominator(g, nu), 1e-12);
  return (1.0 - g * g) / (4.0 * PI * denom * sqrt(denom));
}

// Cornette-Shanks 1992: 3/(8 pi) (1-g^2)(1+nu^2) / ((2+g^2)(1+g^2-2 g nu)^1.5).
float cornetteShanksPhase(float g, float nu) {
  const float denom = max(phaseDenominator(g, nu), 1e-12);
  return 3.0 / (8.0 * PI) * (1.0 - g * g) * (1.0 + nu * nu) / ((2.0 + g * g) * denom * sqrt(denom));
}

float componentPhase(MediumComponent c, float nu) {
  nu = clamp(nu, -1.0, 1.0);
  if (c.kind.y == PHASE_RAYLEIGH) return rayleighPhase(nu);
  if (c.kind.y == PHASE_HG) return henyeyGreensteinPhase(c.phase.x, nu);
  if (c.kind.y == PHASE_CORNETTE_SHANKS) return cornetteShanksPhase(c.phase.x, nu);
  if (c.kind.y == PHASE_TWO_LOBE_HG) {
    return mix(henyeyGreensteinPhase(c.phase.y, nu), henyeyGreensteinPhase(c.phase.x, nu), c.phase.z);
  }
  return 1.0 / (4.0 * PI);
}

// sum_i rho_i(h) sigma_s,i p_i(nu): scattering towards the viewer per unit incident radiance.
vec3 scatteringAt(float h, float nu) {
  vec3 s = vec3(0.0);
  for (int i = 0; i < MAX_COMPONENTS; ++i) {
    if (i < atmosphere.component_count) {
      const MediumComponent c = atmosphere.components[i];
      s += componentDensity(c, h) * c.sigma_s.rgb * componentPhase(c, nu);
    }
  }
  return s;
}
