// LUT parameterizations, written once: compiled as GLSL (float) by the GPU passes and their
// lookups, and as C++ (double) by the CPU reference bake and the tests through
// luts/model/include/sky/model/lut_mapping.h, which defines Number = double and vec2/vec3 = glm::dvec2/dvec3.
// Only constructs valid in both languages: no in/out qualifiers, no swizzle assignment, no
// implicit int -> float conversions, every literal a floating literal.
#ifndef LUT_FN
#define LUT_FN
#define Number float
#endif

// A coordinate in [0, 1] whose end values fall on the first and last texel centres of an
// n-texel axis, so the domain ends are sampled exactly (Bruneton 2017, section 4).
LUT_FN Number texelCoordFromUnit(Number x, Number n) { return 0.5 / n + x * (1.0 - 1.0 / n); }
LUT_FN Number unitFromTexelCoord(Number u, Number n) { return (u - 0.5 / n) / (1.0 - 1.0 / n); }

// Distance from radius r to the top sphere along mu (r <= top), written from (top - r) so that
// the planet-scale squares do not cancel: disc = (Rt - r)(Rt + r) + (r mu)^2.
LUT_FN Number lutDistanceToTop(Number Rt, Number r, Number mu) {
  const Number disc = (Rt - r) * (Rt + r) + r * r * mu * mu;
  return max(-r * mu + sqrt(max(disc, 0.0)), 0.0);
}

// Transmittance LUT (Bruneton 2017): x_r = rho / H with rho = sqrt(r^2 - Rg^2) and
// H = sqrt(Rt^2 - Rg^2); x_mu = (d - d_min) / (d_max - d_min) with d the distance to the top,
// d_min = Rt - r, d_max = rho + H. Both axes texel-centred.
LUT_FN vec2 transmittanceUvFromRMu(Number Rg, Number Rt, Number r, Number mu, vec2 size) {
  const Number H = sqrt(max((Rt - Rg) * (Rt + Rg), 0.0));
  const Number rho = sqrt(max((r - Rg) * (r + Rg), 0.0));
  const Number d = lutDistanceToTop(Rt, r, mu);
  const Number d_min = Rt - r;
  const Number d_max = rho + H;
  const Number x_mu = d_max > d_min ? (d - d_min) / (d_max - d_min) : 0.0;
  const Number x_r = rho / H;
  return vec2(texelCoordFromUnit(clamp(x_mu, 0.0, 1.0), size.x), texelCoordFromUnit(clamp(x_r, 0.0, 1.0), size.y));
}

// Inverse of transmittanceUvFromRMu: (r, mu) at texture coordinate uv.
LUT_FN vec2 transmittanceRMuFromUv(Number Rg, Number Rt, vec2 uv, vec2 size) {
  const Number x_mu = unitFromTexelCoord(uv.x, size.x);
  const Number x_r = unitFromTexelCoord(uv.y, size.y);
  const Number H = sqrt(max((Rt - Rg) * (Rt + Rg), 0.0));
  const Number rho = H * x_r;
  const Number r = sqrt(rho * rho + Rg * Rg);
  const Number d_min = Rt - r;
  const Number d_max = rho + H;
  const Number d = d_min + x_mu * (d_max - d_min);
  // mu from d: Rt^2 = r^2 + 2 r mu d + d^2, so mu = (H^2 - rho^2 - d^2) / (2 r d); mu = 1 at d = 0.
  const Number mu = d == 0.0 ? 1.0 : clamp((H * H - rho * rho - d * d) / (2.0 * r * d), -1.0, 1.0);
  return vec2(r, mu);
}

// Multiple-scattering and irradiance LUTs: altitude linear in [0, Rt - Rg]; mu_s in [-1, 1]
// through x = 0.5 + 0.5 sign(mu_s) sqrt(|mu_s|), so texels crowd at the horizon, where the
// twilight values fall by orders of magnitude per degree (a linear mu_s axis, as in Hillaire
// 2020, overestimated the sky at sun zenith 96 deg by 250% through linear interpolation).
LUT_FN Number unitFromMuS(Number mu_s) {
  const Number m = clamp(mu_s, -1.0, 1.0);
  return 0.5 + 0.5 * (m < 0.0 ? -sqrt(-m) : sqrt(m));
}
LUT_FN Number muSFromUnit(Number x) {
  const Number a = 2.0 * x - 1.0;
  return a < 0.0 ? -a * a : a * a;
}
LUT_FN vec2 multipleScatteringUvFromHMuS(Number Rg, Number Rt, Number h, Number mu_s, vec2 size) {
  return vec2(texelCoordFromUnit(unitFromMuS(mu_s), size.x),
              texelCoordFromUnit(clamp(h / (Rt - Rg), 0.0, 1.0), size.y));
}
LUT_FN vec2 multipleScatteringHMuSFromUv(Number Rg, Number Rt, vec2 uv, vec2 size) {
  return vec2(unitFromTexelCoord(uv.y, size.y) * (Rt - Rg), muSFromUnit(unitFromTexelCoord(uv.x, size.x)));
}

// Sky-view LUT (Hillaire 2020, section 5.3), per view at camera radius r: u = azimuth from the
// sun / (2 pi), wrapping (the texture repeats in u, so the wrap has no seam); v non-linear in the
// view zenith angle theta so that texels crowd at the horizon: with the horizon at
// theta_h = pi - beta, beta = acos(sqrt(r^2 - Rg^2) / r),
//   above (theta < theta_h): v = 0.5 (1 - sqrt(1 - theta / theta_h))
//   below:                   v = 0.5 (1 + sqrt((theta - theta_h) / beta))
// and v texel-centred, so the zenith and the nadir sit on texel centres.
LUT_FN Number skyViewHorizonZenith(Number Rg, Number r) {
  const Number cos_beta = sqrt(max((r - Rg) * (r + Rg), 0.0)) / r;
  return 3.14159265358979 - acos(clamp(cos_beta, -1.0, 1.0));
}
LUT_FN vec2 skyViewUvFromZenithAzimuth(Number Rg, Number r, Number theta, Number phi, vec2 size) {
  const Number theta_h = skyViewHorizonZenith(Rg, r);
  const Number beta = 3.14159265358979 - theta_h;
  Number v = 0.0;
  if (theta < theta_h) v = 0.5 * (1.0 - sqrt(max(1.0 - theta / theta_h, 0.0)));
  else v = 0.5 * (1.0 + sqrt(clamp((theta - theta_h) / max(beta, 1e-6), 0.0, 1.0)));
  const Number u = phi / (2.0 * 3.14159265358979);
  return vec2(u - floor(u), texelCoordFromUnit(v, size.y));
}
LUT_FN vec2 skyViewZenithAzimuthFromUv(Number Rg, Number r, vec2 uv, vec2 size) {
  const Number theta_h = skyViewHorizonZenith(Rg, r);
  const Number beta = 3.14159265358979 - theta_h;
  const Number v = unitFromTexelCoord(uv.y, size.y);
  Number theta = 0.0;
  if (v < 0.5) {
    const Number a = 1.0 - 2.0 * v;
    theta = theta_h * (1.0 - a * a);
  } else {
    const Number b = 2.0 * v - 1.0;
    theta = theta_h + beta * b * b;
  }
  return vec2(theta, 2.0 * 3.14159265358979 * uv.x);
}

// Irradiance LUT (Bruneton 2017): horizontal-plane irradiance E(h, mu_s), linear in both.
LUT_FN vec2 irradianceUvFromHMuS(Number Rg, Number Rt, Number h, Number mu_s, vec2 size) {
  return multipleScatteringUvFromHMuS(Rg, Rt, h, mu_s, size);
}
LUT_FN vec2 irradianceHMuSFromUv(Number Rg, Number Rt, vec2 uv, vec2 size) {
  return multipleScatteringHMuSFromUv(Rg, Rt, uv, size);
}
