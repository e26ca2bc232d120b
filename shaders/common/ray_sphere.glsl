// Ray-sphere distances for a ray that starts at radius r (altitude h = r - R_ground) with
// direction cosine mu against the local vertical. Written from altitudes so that r^2 - R^2 is
// never formed by cancellation in float: r^2 - R^2 = (r - R)(r + R).

// Discriminant of |o + t d| = R: t^2 + 2 r mu t + (r^2 - R^2) = 0, with dr = r - R.
float raySphereDiscriminant(float r, float mu, float dr, float R) {
  return r * r * mu * mu - dr * (r + R);
}

// Distance to the top sphere from inside (dr_top = r - R_top <= 0): the far root, no cancellation.
float distanceToTopFromInside(float r, float mu, float dr_top, float R_top) {
  const float disc = max(raySphereDiscriminant(r, mu, dr_top, R_top), 0.0);
  return max(-r * mu + sqrt(disc), 0.0);
}

// Distance to the ground sphere (h = r - R_ground >= 0), or -1 when the ray misses it.
// Near root in the stable form t = c / (-r mu + sqrt(disc)) with c = h (r + R).
float distanceToGround(float r, float mu, float h, float R_ground) {
  if (mu >= 0.0) return -1.0;
  const float disc = raySphereDiscriminant(r, mu, h, R_ground);
  if (disc < 0.0) return -1.0;
  const float q = -r * mu + sqrt(disc);
  return q > 0.0 ? h * (r + R_ground) / q : 0.0;
}

// Where the ray from a camera above the atmosphere (planet-centred radius r > R_top, unit local
// vertical n, unit direction d, mu = n . d) enters the top sphere; false (entry = the camera's own
// point) if it misses it.
// Formed from the impact parameter b = r sin(theta), with sin^2(theta) = |v|^2 and v = d - mu n
// (d's part across the vertical), not from the discriminant r^2 mu^2 - (r^2 - R_top^2): from
// 36000 km that difference of two ~1.8e15 m^2 terms keeps ~1e-4 of the ~7.7e11 m^2 of a limb ray,
// and the entry point, forced onto the sphere, then sat ~12 m off in tangent altitude (the limb's
// radiance changes by percent per 10 m at the planet's edge). Here:
//   entry = r (s2 n - mu v) - c d,   c = sqrt((R_top - b)(R_top + b)),   s2 = |v|^2,
// the point b from the centre across d (|r (s2 n - mu v)| = b, orthogonal to d) moved back by the
// half chord c; every term is O(1) x a radius, no cancellation. mu at the entry is -c / R_top and
// t_in = -r mu - c (its float error, metres along the ray, moves no sample off the ray).
bool enterAtmosphereFromAbove(vec3 n, float r, vec3 d, float R_top, out vec3 entry, out float mu_entry,
                              out float t_in) {
  const float mu = dot(n, d);
  entry = r * n;  // unchanged on a miss
  mu_entry = mu;
  t_in = 0.0;
  const vec3 v = d - mu * n;
  const float s2 = dot(v, v);
  const float b = r * sqrt(s2);
  if (mu >= 0.0 || b >= R_top) return false;
  const float c = sqrt((R_top - b) * (R_top + b));
  entry = r * (s2 * n - mu * v) - c * d;
  mu_entry = -c / R_top;
  t_in = max(-r * mu - c, 0.0);
  return true;
}
