// The view ray clipped to the cloud shell bottom_m <= h <= top_m (docs/clouds.md section 1).
// Needs ray_sphere.glsl. All spheres share the planet centre; distances come from the stable
// quadratic (the root of larger magnitude first, the other as c / q), with c = r^2 - R_s^2 written
// from altitudes as (h - h_s)(r + R_s): no planet-scale cancellation in float.

// Both roots of |o + t d| = R_s for a ray at radius r, cosine mu, altitude offset dr = r - R_s;
// false when the ray misses the sphere (a grazing ray within rounding counts as a miss).
bool cloudSphereRoots(float r, float mu, float dr, float R_s, out float t_near, out float t_far) {
  t_near = 0.0;
  t_far = 0.0;
  const float disc = raySphereDiscriminant(r, mu, dr, R_s);
  if (disc < 0.0) return false;
  const float b = -r * mu;
  const float q = b + (b >= 0.0 ? sqrt(disc) : -sqrt(disc));
  const float c = dr * (r + R_s);
  const float t1 = q;
  const float t2 = q != 0.0 ? c / q : 0.0;
  t_near = min(t1, t2);
  t_far = max(t1, t2);
  return true;
}

// Up to two intervals of the ray inside the shell, ahead of the camera and in front of the
// ground and of `t_max` (opaque geometry); count 0 when the ray never crosses the shell.
struct CloudSegments {
  vec2 seg[2];
  int count;
};

CloudSegments cloudShellSegments(float R_g, float h0, float mu, float bottom, float top, float t_max) {
  CloudSegments s;
  s.seg[0] = vec2(0.0);
  s.seg[1] = vec2(0.0);
  s.count = 0;
  const float r0 = R_g + h0;
  float a0, a1;
  if (!cloudSphereRoots(r0, mu, h0 - top, R_g + top, a0, a1) || a1 <= 0.0) return s;
  a0 = max(a0, 0.0);
  // The ground ends the ray.
  float g0, g1;
  if (cloudSphereRoots(r0, mu, h0, R_g, g0, g1) && g1 > 0.0) t_max = min(t_max, max(g0, 0.0));
  a1 = min(a1, t_max);
  float b0, b1;
  const bool inner = cloudSphereRoots(r0, mu, h0 - bottom, R_g + bottom, b0, b1);
  vec2 candidates[2];
  candidates[0] = inner ? vec2(a0, min(a1, b0)) : vec2(a0, a1);
  candidates[1] = inner ? vec2(max(a0, b1), a1) : vec2(0.0);
  for (int i = 0; i < 2; ++i) {
    if (candidates[i].y > candidates[i].x) {
      s.seg[s.count] = candidates[i];
      s.count += 1;
    }
  }
  return s;
}
