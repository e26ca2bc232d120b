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

// Sun transmittance LUT: <T(r, mu')> over the solar disc (angular radius alpha) centred at mu_s,
// the parts of the disc below the horizon counting 0. Rows as the transmittance LUT (x_r = rho /
// H); along a row mu_s runs from mu_lo(r) = cos_h - sin_h alpha (the disc just hidden; sin_h =
// Rg / r, cos_h = -sqrt(1 - sin_h^2)) to 1 as mu_s = mu_lo + (1 - mu_lo) x^2: texels crowd at the
// horizon, where the disc sets and its rays graze the planet (the transmittance changes by
// orders of magnitude within the disc there, so the average is not the centre's value: 3% at
// the zenith of a sun 6 deg below the horizon, 25% near its horizon). Each row is read at the
// same offset from its own horizon, so the setting edge stays aligned between rows.
LUT_FN Number sunTransmittanceLowMu(Number Rg, Number r, Number alpha) {
  const Number sin_h = Rg / max(r, Rg);
  return -sqrt(max(1.0 - sin_h * sin_h, 0.0)) - sin_h * alpha;
}
LUT_FN vec2 sunTransmittanceUvFromRMuS(Number Rg, Number Rt, Number alpha, Number r, Number mu_s, vec2 size) {
  const Number H = sqrt(max((Rt - Rg) * (Rt + Rg), 0.0));
  const Number rho = sqrt(max((r - Rg) * (r + Rg), 0.0));
  const Number lo = sunTransmittanceLowMu(Rg, r, alpha);
  const Number x = sqrt(clamp((mu_s - lo) / (1.0 - lo), 0.0, 1.0));
  return vec2(texelCoordFromUnit(x, size.x), texelCoordFromUnit(clamp(rho / H, 0.0, 1.0), size.y));
}
LUT_FN vec2 sunTransmittanceRMuSFromUv(Number Rg, Number Rt, Number alpha, vec2 uv, vec2 size) {
  const Number H = sqrt(max((Rt - Rg) * (Rt + Rg), 0.0));
  const Number rho = H * unitFromTexelCoord(uv.y, size.y);
  const Number r = sqrt(rho * rho + Rg * Rg);
  const Number lo = sunTransmittanceLowMu(Rg, r, alpha);
  const Number x = unitFromTexelCoord(uv.x, size.x);
  return vec2(r, min(lo + (1.0 - lo) * x * x, 1.0));
}

// Multiple-scattering and irradiance LUTs: altitude as y = sqrt(h / (Rt - Rg)), so rows crowd at
// the ground (earth, 32 rows: the first above the ground at 62 m, the last 3.8 km below the top).
// In twilight the field near the ground changes fastest with altitude: a point 1 km up sees the
// sun 1 deg less deep below its horizon, and the field falls by ~e per degree. With altitude
// linear (1.9 km per row) the ground seen from 1 km at sun zenith 96 deg was 15-38% too bright
// near the horizon and the twilight test's sun 90-102 deg p95 was 12.1%; with the sqrt map 3.6%
// (docs/atmosphere.md, "Twilight and the limb"). The sun relative to
// the horizon seen from the point (mu_h = -sqrt(1 - (Rg / r)^2), the cosine of its zenith angle),
// in two pieces that meet at the unit coordinate x_b (lutHorizonSplit):
//   x in [x_b, 1] (sun above that horizon): mu_s = mu_h + (1 - mu_h) u^2, u = (x - x_b) / (1 - x_b),
//     so texels crowd where the sun sets, as the sqrt map of mu_s did for the ground;
//   x in [0, x_b) (sun below it, the point in the planet's shadow): the sun's depth below the
//     horizon, linear, delta = (1 - x / x_b) kTwilightDepth, clamped there (beyond it the field is
//     < 1e-8 of noon).
// In the shadow the field falls by about e per degree of depth; measuring the depth from the
// point's own horizon keeps the shadow's edge at the same texel for every altitude (with one
// mu_s axis for all altitudes it moved from mu_s = 0 at the ground to -0.14 at 60 km, across
// texels), and the shadow side gets half the texels (a sqrt map of mu_s spent 2.3 deg per texel
// there and overestimated the sky at sun zenith 96-108 deg by 20-280% median).
// x_b = floor(n / 2) / (n - 1) puts a texel centre exactly on the horizon for any width n. The
// map has a kink there (depth and u^2 pieces), so bilinear filtering between a texel on each
// side mixes values that the two pieces place at unequal distances from the horizon: with the
// kink between two centres (x_b = 0.5, n even) the ground's irradiance at sun zenith 90 deg came
// out 6% low and the sky seen from the ground 6.4% median off (docs/atmosphere.md).
// The depth is evaluated from sin(delta) = mu_h sqrt(1 - mu_s^2) - sqrt(1 - mu_h^2) mu_s, not as a
// difference of asin's (float asin/acos near the horizon err by ~1e-4 rad).
const Number kTwilightDepth = 0.41887902047863906;  // 24 deg
LUT_FN Number lutHorizonMu(Number Rg, Number h) {
  const Number r = Rg + max(h, 0.0);
  return -sqrt(max(h, 0.0) * (r + Rg)) / r;
}
LUT_FN Number lutHorizonSplit(Number n) { return floor(0.5 * n) / (n - 1.0); }
LUT_FN Number unitFromHMuS(Number Rg, Number h, Number mu_s, Number n) {
  const Number mu_h = lutHorizonMu(Rg, h);
  const Number x_b = lutHorizonSplit(n);
  const Number m = clamp(mu_s, -1.0, 1.0);
  if (m >= mu_h) return x_b + (1.0 - x_b) * sqrt(clamp((m - mu_h) / (1.0 - mu_h), 0.0, 1.0));
  const Number sin_delta = mu_h * sqrt(max(1.0 - m * m, 0.0)) - sqrt(max(1.0 - mu_h * mu_h, 0.0)) * m;
  return x_b * (1.0 - min(asin(clamp(sin_delta, 0.0, 1.0)) / kTwilightDepth, 1.0));
}
LUT_FN Number muSFromHUnit(Number Rg, Number h, Number x, Number n) {
  const Number mu_h = lutHorizonMu(Rg, h);
  const Number x_b = lutHorizonSplit(n);
  if (x >= x_b) {
    const Number u = (x - x_b) / (1.0 - x_b);
    return min(mu_h + (1.0 - mu_h) * u * u, 1.0);
  }
  const Number delta = (1.0 - x / x_b) * kTwilightDepth;  // mu_s = cos(theta_h + delta)
  return mu_h * cos(delta) - sqrt(max(1.0 - mu_h * mu_h, 0.0)) * sin(delta);
}
LUT_FN vec2 multipleScatteringUvFromHMuS(Number Rg, Number Rt, Number h, Number mu_s, vec2 size) {
  return vec2(texelCoordFromUnit(unitFromHMuS(Rg, h, mu_s, size.x), size.x),
              texelCoordFromUnit(sqrt(clamp(h / (Rt - Rg), 0.0, 1.0)), size.y));
}
LUT_FN vec2 multipleScatteringHMuSFromUv(Number Rg, Number Rt, vec2 uv, vec2 size) {
  const Number y = unitFromTexelCoord(uv.y, size.y);
  const Number h = y * y * (Rt - Rg);
  return vec2(h, muSFromHUnit(Rg, h, unitFromTexelCoord(uv.x, size.x), size.x));
}

// Sky-view LUT (Hillaire 2020, section 5.3), per view at camera radius r. Columns: the azimuth
// from the sun's, folded to |phi| in [0, pi]: the sky of a spherically symmetric atmosphere over a
// uniform ground is mirror-symmetric about the sun's vertical plane, so a full turn would store
// every value twice. Texel-centred, u = (|phi| / pi (W - 1) + 0.5) / W: the sun's azimuth and the
// antisolar one sit on texel centres (the texture clamps in u), where the even function has zero
// slope and the fold no kink. Half the columns of a full turn at the same azimuth step leave
// texels for the rows, where twilight needs them. Rows non-linear in
// the view zenith angle theta so that texels crowd at the horizon, with the horizon at
// theta_h = pi - beta, beta = acos(sqrt(r^2 - Rg^2) / r):
//   sky, rows 0 .. n_s - 1 (n_s = floor(H / 2)):  s = 1 - sqrt(1 - theta / theta_h) in [0, 1]
//     from the zenith to the horizon, at row coordinate s (n_s - 1);
//   ground, rows n_s .. H - 1: g = sqrt((theta - theta_h) / beta) in [0, 1] from the horizon to
//     the nadir, at row coordinate n_s + g (H - n_s - 1).
// Each half is texel-centred on its own: the zenith, both sides of the horizon and the nadir sit
// on texel centres, and no lookup falls between the halves, so bilinear filtering never mixes a
// sky texel with a ground texel across the horizon's discontinuity (one texel-centred axis over
// both halves put the horizon between two rows: a view exactly at the horizon came out 42% off,
// and the ground seen from 1 km just below it took light from the sky row above). A view exactly
// at the horizon (theta = theta_h, a tangent ray) is a sky view. The bakes evaluate row n_s - 1 as
// the horizon's sky limit and row n_s as its ground limit (the tangent ray that touches the
// ground), whatever float rounding says of a ray at exactly theta_h.
LUT_FN Number skyViewHorizonZenith(Number Rg, Number r) {
  const Number cos_beta = sqrt(max((r - Rg) * (r + Rg), 0.0)) / r;
  return 3.14159265358979 - acos(clamp(cos_beta, -1.0, 1.0));
}
LUT_FN vec2 skyViewUvFromZenithAzimuth(Number Rg, Number r, Number theta, Number phi, vec2 size) {
  const Number theta_h = skyViewHorizonZenith(Rg, r);
  const Number beta = 3.14159265358979 - theta_h;
  const Number n_s = floor(0.5 * size.y);
  Number row = 0.0;
  if (theta <= theta_h) row = (1.0 - sqrt(max(1.0 - theta / theta_h, 0.0))) * (n_s - 1.0);
  else row = n_s + sqrt(clamp((theta - theta_h) / max(beta, 1e-6), 0.0, 1.0)) * (size.y - n_s - 1.0);
  const Number turns = phi / (2.0 * 3.14159265358979);
  const Number folded = 2.0 * abs(turns - floor(turns + 0.5));  // |phi| / pi, in [0, 1]
  return vec2((folded * (size.x - 1.0) + 0.5) / size.x, (row + 0.5) / size.y);
}
LUT_FN vec2 skyViewZenithAzimuthFromUv(Number Rg, Number r, vec2 uv, vec2 size) {
  const Number theta_h = skyViewHorizonZenith(Rg, r);
  const Number beta = 3.14159265358979 - theta_h;
  const Number n_s = floor(0.5 * size.y);
  const Number row = uv.y * size.y - 0.5;
  Number theta = 0.0;
  if (row < n_s - 0.5) {
    const Number a = 1.0 - clamp(row / (n_s - 1.0), 0.0, 1.0);
    theta = theta_h * (1.0 - a * a);
  } else {
    const Number b = clamp((row - n_s) / (size.y - n_s - 1.0), 0.0, 1.0);
    theta = theta_h + beta * b * b;
  }
  const Number folded = clamp((uv.x * size.x - 0.5) / (size.x - 1.0), 0.0, 1.0);
  return vec2(theta, 3.14159265358979 * folded);
}

// Irradiance LUT: horizontal-plane irradiance E(h, mu_s), the multiple-scattering LUT's map.
LUT_FN vec2 irradianceUvFromHMuS(Number Rg, Number Rt, Number h, Number mu_s, vec2 size) {
  return multipleScatteringUvFromHMuS(Rg, Rt, h, mu_s, size);
}
LUT_FN vec2 irradianceHMuSFromUv(Number Rg, Number Rt, vec2 uv, vec2 size) {
  return multipleScatteringHMuSFromUv(Rg, Rt, uv, size);
}
