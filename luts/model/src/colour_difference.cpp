#include "sky/model/colour_difference.h"

#include <cmath>
#include <numbers>

namespace sky::model {

namespace {

double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }
double radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace

Lab xyzToLab(const Xyz& c, const Xyz& white) {
  const double fx = labF(c.x / white.x), fy = labF(c.y / white.y), fz = labF(c.z / white.z);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

Xyz d65White(double y) {
  constexpr double x = 0.31271, yc = 0.32902;
  return {y * x / yc, y, y * (1 - x - yc) / yc};
}

double ciede2000(const Lab& r, const Lab& s) {
  // Sharma et al. 2005, equations (1)-(19), angles in degrees.
  const double c1 = std::hypot(r.a, r.b), c2 = std::hypot(s.a, s.b);
  const double c_bar = 0.5 * (c1 + c2);
  const double c7 = std::pow(c_bar, 7);
  const double g = 0.5 * (1 - std::sqrt(c7 / (c7 + std::pow(25.0, 7))));
  const double a1 = (1 + g) * r.a, a2 = (1 + g) * s.a;
  const double cp1 = std::hypot(a1, r.b), cp2 = std::hypot(a2, s.b);
  auto hue = [](double b, double a) {
    if (a == 0 && b == 0) return 0.0;
    const double h = degrees(std::atan2(b, a));
    return h < 0 ? h + 360 : h;
  };
  const double h1 = hue(r.b, a1), h2 = hue(s.b, a2);
  const double dl = s.l - r.l, dc = cp2 - cp1;
  double dh = 0;
  if (cp1 * cp2 != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    else if (dh < -180) dh += 360;
  }
  const double d_hue = 2 * std::sqrt(cp1 * cp2) * std::sin(radians(dh / 2));
  const double l_bar = 0.5 * (r.l + s.l), cp_bar = 0.5 * (cp1 + cp2);
  double h_bar = h1 + h2;
  if (cp1 * cp2 != 0) {
    if (std::abs(h1 - h2) <= 180) h_bar = 0.5 * (h1 + h2);
    else if (h1 + h2 < 360) h_bar = 0.5 * (h1 + h2 + 360);
    else h_bar = 0.5 * (h1 + h2 - 360);
  }
  const double t = 1 - 0.17 * std::cos(radians(h_bar - 30)) + 0.24 * std::cos(radians(2 * h_bar)) +
                   0.32 * std::cos(radians(3 * h_bar + 6)) - 0.20 * std::cos(radians(4 * h_bar - 63));
  const double d_theta = 30 * std::exp(-std::pow((h_bar - 275) / 25, 2));
  const double cp7 = std::pow(cp_bar, 7);
  const double rc = 2 * std::sqrt(cp7 / (cp7 + std::pow(25.0, 7)));
  const double l50 = (l_bar - 50) * (l_bar - 50);
  const double sl = 1 + 0.015 * l50 / std::sqrt(20 + l50);
  const double sc = 1 + 0.045 * cp_bar;
  const double sh = 1 + 0.015 * cp_bar * t;
  const double rt = -std::sin(radians(2 * d_theta)) * rc;
  const double el = dl / sl, ec = dc / sc, eh = d_hue / sh;
  return std::sqrt(el * el + ec * ec + eh * eh + rt * ec * eh);
}

}  // namespace sky::model
