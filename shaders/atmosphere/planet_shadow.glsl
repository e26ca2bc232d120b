// The planet's shadow on a ray, and march steps that resolve it. Needs contract/atmosphere_block.glsl.
//
// umbraInterval: the part of the ray o + t d inside the umbra of the sun's centre (behind the
// terminator plane, p.s < 0, and within the cylinder |p - (p.s) s| < R about the sun's axis), as
// (t_in, t_out); empty (t_in >= t_out) if the ray misses it. On the cylinder
// |p_perp|^2 - R^2 = a t^2 + b t + c with c = h0 (r0 + R) - (o.s)^2 (|o|^2 - R^2 from the
// altitude: no cancellation of planet-scale squares in float).
vec2 umbraInterval(vec3 o, float h0, vec3 d, vec3 s) {
  const float R = atmosphere.bottom_radius;
  const float os = dot(o, s), ds = dot(d, s);
  const float a = 1.0 - ds * ds;
  const float b = 2.0 * (dot(o, d) - os * ds);
  const float c = h0 * (length(o) + R) - os * os;
  vec2 t = vec2(-1e30, 1e30);
  if (a < 1e-6) {
    if (c >= 0.0) return vec2(1.0, 0.0);  // parallel to the axis, outside the cylinder
  } else {
    const float disc = b * b - 4.0 * a * c;
    if (disc <= 0.0) return vec2(1.0, 0.0);
    const float q = -0.5 * (b + (b >= 0.0 ? sqrt(disc) : -sqrt(disc)));
    const float t1 = q / a, t2 = q != 0.0 ? c / q : t1;
    t = vec2(min(t1, t2), max(t1, t2));
  }
  // Behind the terminator plane: os + t ds < 0.
  if (ds > 0.0) t.y = min(t.y, -os / ds);
  else if (ds < 0.0) t.x = max(t.x, -os / ds);
  else if (os >= 0.0) return vec2(1.0, 0.0);
  return t;
}

// A march of `steps` steps over [0, D] in up to three pieces, cut where the ray enters and leaves
// the umbra: [edge[i], edge[i + 1]] gets count[i] steps. In twilight the single scattering comes
// only from the lit part beyond the shadow, often a few kilometres of a 100 km ray, which steps
// over the whole ray missed or overstepped (tens of percent at sun zenith 96-100 deg); so where
// the ray has a lit and a shadowed part, the lit part(s) get half the steps (split by length),
// the shadowed part the rest. A ray wholly lit or wholly shadowed is one piece.
struct MarchPieces {
  float edge[4];
  int count[3];
};

MarchPieces shadowPieces(vec3 o, float h0, vec3 d, vec3 s, float D, int steps) {
  const vec2 u = umbraInterval(o, h0, d, s);
  const float a = clamp(u.x, 0.0, D), b = clamp(u.y, 0.0, D);
  const bool lit_before = b > a && a > 0.0, lit_after = b > a && b < D;
  MarchPieces p;
  if (!(lit_before || lit_after) || steps < 4) {
    p.edge = float[4](0.0, D, D, D);
    p.count = int[3](steps, 0, 0);
    return p;
  }
  const int lit = steps / 2;
  const int before = lit_before ? (lit_after ? clamp(int(float(lit) * a / (a + D - b) + 0.5), 1, lit - 1) : lit) : 0;
  p.edge = float[4](0.0, a, b, D);
  p.count = int[3](before, steps - lit, lit - before);
  return p;
}

// Step k (0 <= k < total steps) of the pieces, in increasing t: the centre t of its interval and
// its width dt. quadratic: within a piece of n steps over [e0, e1], L = e1 - e0, the intervals
// [e0 + L (j/n)^2, e0 + L ((j+1)/n)^2] (dense at the piece's start: the camera, or the shadow's
// edge), or with dense_at_end their mirror image about the piece's centre (a ray from above the
// atmosphere down to the ground, whose densest air is at its end); else uniform.
void pieceStep(MarchPieces p, int k, bool quadratic, bool dense_at_end, out float t, out float dt) {
  const int i = k < p.count[0] ? 0 : k < p.count[0] + p.count[1] ? 1 : 2;
  const int j = i == 0 ? k : i == 1 ? k - p.count[0] : k - p.count[0] - p.count[1];
  const float n = float(p.count[i]), e0 = p.edge[i], L = p.edge[i + 1] - p.edge[i];
  if (quadratic) {
    // Dense at the end: the start's interval q = n - 1 - j, measured back from e1.
    const float q = dense_at_end ? n - 1.0 - float(j) : float(j);
    const float u = L * (q * q + q + 0.5) / (n * n);
    t = dense_at_end ? p.edge[i + 1] - u : e0 + u;
    dt = L * (2.0 * q + 1.0) / (n * n);
  } else {
    t = e0 + L * (float(j) + 0.5) / n;
    dt = L / n;
  }
}
