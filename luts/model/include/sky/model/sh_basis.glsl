// Real spherical harmonics of degree l <= 3 that are even in the azimuth phi (cos(m phi) terms):
// the radiance field at a point of a spherically symmetric atmosphere is symmetric about the
// vertical plane through the sun, so the sin(m phi) terms vanish. Orthonormal over the sphere:
//   Y_lm = K_lm P_l^m(cos theta) cos(m phi), K_lm = sqrt((2l+1)/(4 pi) (l-m)!/(l+m)!) (x sqrt 2, m > 0)
// in the local frame z = up, x = towards the sun's azimuth. Written from x = cos theta,
// a = sin theta cos phi and s2 = sin^2 theta, so no division by sin theta is needed:
//   sin^2 cos 2phi = 2 a^2 - s2,  sin^3 cos 3phi = 4 a^3 - 3 a s2.
// Shared by GLSL and C++ (luts/model/include/sky/model/lut_mapping.h includes it after lut_mapping.glsl).
// Order k: (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3); band l(k) = SH_BAND[k].
#ifndef LUT_FN
#define LUT_FN
#define Number float
#endif

LUT_FN Number shBasis(int k, Number x, Number a, Number s2) {
  if (k == 0) return 0.28209479177387814;
  if (k == 1) return 0.4886025119029199 * x;
  if (k == 2) return 0.4886025119029199 * a;
  if (k == 3) return 0.31539156525252005 * (3.0 * x * x - 1.0);
  if (k == 4) return 1.0925484305920792 * x * a;
  if (k == 5) return 0.5462742152960396 * (2.0 * a * a - s2);
  if (k == 6) return 0.3731763325901154 * (5.0 * x * x * x - 3.0 * x);
  if (k == 7) return 0.4570457994644658 * (5.0 * x * x - 1.0) * a;
  if (k == 8) return 1.4453057213202773 * x * (2.0 * a * a - s2);
  return 0.5900435899266436 * (4.0 * a * a * a - 3.0 * a * s2);
}

LUT_FN int shBand(int k) { return k == 0 ? 0 : k < 3 ? 1 : k < 6 ? 2 : 3; }
