// Optical depth along a ray by composite Gauss-Legendre quadrature: the ray from radius r with
// direction cosine mu, over [0, d], is cut at its lowest point and where it crosses the kinks of
// layer profiles (the ozone tent's 10/25/40 km), so every piece has a smooth integrand, and each
// piece into `segments` equal parts with 8 nodes. 8-point Gauss-Legendre on exp(-x) over 6 scale
// heights errs by < 1e-9 relative.
// Needs contract/atmosphere_block.glsl, medium.glsl, common/gauss_legendre.glsl.


// Altitude at distance t along the ray (r0, h0, mu); no planet-scale cancellation:
// r(t)^2 - R^2 = h0 (r0 + R) + t (2 r0 mu + t).
float altitudeAt(float r0, float h0, float mu, float t) {
  const float R = atmosphere.bottom_radius;
  const float b = t * (2.0 * r0 * mu + t);
  return (h0 * (r0 + R) + b) / (sqrt(max(r0 * r0 + b, 0.0)) + R);
}

vec3 opticalDepthPiece(float r0, float h0, float mu, float t0, float t1, int segments) {
  vec3 tau = vec3(0.0);
  const float L = (t1 - t0) / float(segments);
  for (int s = 0; s < segments; ++s) {
    const float c = t0 + (float(s) + 0.5) * L;
    for (int k = 0; k < 4; ++k) {  // constant trip count: unrolled, no loop budget spent
      const float dt = 0.5 * L * GL8_NODE[k];
      tau += 0.5 * L * GL8_WEIGHT[k] *
             (extinctionAt(altitudeAt(r0, h0, mu, c - dt)) + extinctionAt(altitudeAt(r0, h0, mu, c + dt)));
    }
  }
  return tau;
}

// Distance along the ray (r0, h0, mu) to where it crosses altitude `alt`, on the ascending
// (far root) or descending (near root) side; -1 if it never does. Stable roots: with
// c = (h0 - alt)(r0 + Rs), the product of the roots is c and no difference of near-equal terms
// is formed.
float crossingDistance(float r0, float h0, float mu, float alt, bool ascending) {
  const float Rs = atmosphere.bottom_radius + alt;
  const float c = (h0 - alt) * (r0 + Rs);
  const float disc = r0 * r0 * mu * mu - c;
  if (disc < 0.0) return -1.0;
  const float s = sqrt(disc);
  if (ascending) return mu >= 0.0 ? -c / (r0 * mu + s) : -r0 * mu + s;
  return mu < 0.0 ? c / (-r0 * mu + s) : -1.0;
}

// A monotonic piece cut again at the kinks of layer profiles it crosses, in order along the ray.
vec3 opticalDepthMonotonic(float r0, float h0, float mu, float t0, float t1, bool ascending, int segments) {
  vec3 tau = vec3(0.0);
  float a = t0;
  for (int k = 0; k < 8; ++k) {  // constant trip count: unrolled
    if (k < atmosphere.kink_count) {
      const int i = ascending ? k : atmosphere.kink_count - 1 - k;
      const float t = crossingDistance(r0, h0, mu, atmosphere.kink_altitude[i / 4][i % 4], ascending);
      if (t > a && t < t1) {
        tau += opticalDepthPiece(r0, h0, mu, a, t, segments);
        a = t;
      }
    }
  }
  return tau + opticalDepthPiece(r0, h0, mu, a, t1, segments);
}

vec3 opticalDepth(float r0, float h0, float mu, float d, int segments) {
  const float t_low = clamp(-r0 * mu, 0.0, d);  // the ray's lowest point
  vec3 tau = vec3(0.0);
  if (t_low > 0.0) tau += opticalDepthMonotonic(r0, h0, mu, 0.0, t_low, false, segments);
  if (d > t_low) tau += opticalDepthMonotonic(r0, h0, mu, t_low, d, true, segments);
  return tau;
}
