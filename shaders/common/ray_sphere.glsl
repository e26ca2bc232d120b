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

// Entry and exit distances of the top sphere for a camera above it (dr_top > 0); returns false
// if the ray misses the atmosphere.
bool enterAtmosphereFromAbove(float r, float mu, float dr_top, float R_top, out float t_in,
                              out float t_out) {
  const float disc = raySphereDiscriminant(r, mu, dr_top, R_top);
  if (mu >= 0.0 || disc < 0.0) return false;
  const float q = -r * mu + sqrt(disc);
  t_in = dr_top * (r + R_top) / q;
  t_out = q;
  return true;
}
