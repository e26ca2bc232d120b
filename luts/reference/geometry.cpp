#include "geometry.h"

#include <algorithm>
#include <cmath>

namespace sky::ref {

SphereHit intersectSphereFromAltitude(double r, double mu, double R, double h) {
  // t^2 + 2 r mu t + (r^2 - R^2) = 0, with r^2 - R^2 = h (r + R) from the altitude.
  const double b = r * mu;
  const double c = h * (r + R);
  // disc = b^2 - c = R^2 - r^2 (1 - mu^2), with r^2 - R^2 taken from h: no cancellation.
  double disc = b * b - c;
  SphereHit out;
  if (disc < -kTangentTolerance * R * R) return out;
  disc = std::max(disc, 0.0);
  const double s = std::sqrt(disc);
  // Stable quadratic: q = -(b + sign(b) s); roots q and c / q.
  const double q = -(b + std::copysign(s, b));
  double t0, t1;
  if (q != 0) {
    t0 = q;
    t1 = c / q;
  } else {
    t0 = t1 = 0;  // b = 0 and disc = 0: r = R, tangent at the origin
  }
  out.hit = true;
  out.t_near = std::min(t0, t1);
  out.t_far = std::max(t0, t1);
  return out;
}

SphereHit intersectSphere(double r, double mu, double R) {
  return intersectSphereFromAltitude(r, mu, R, r - R);
}

bool rayHitsGround(double r, double mu, double Rb) {
  if (mu >= 0) return false;
  // Tangent or secant to the ground ahead: (r mu)^2 >= r^2 - Rb^2 = h (r + Rb).
  const double h = r - Rb;
  return r * mu * r * mu >= h * (r + Rb) - kTangentTolerance * Rb * Rb;
}

double distanceToGround(double r, double mu, double Rb) {
  const SphereHit hit = intersectSphere(r, mu, Rb);
  return std::max(hit.t_near, 0.0);
}

double distanceToTop(double r, double mu, double Rt) {
  const SphereHit hit = intersectSphere(std::min(r, Rt), mu, Rt);
  return std::max(hit.t_far, 0.0);
}

double horizonMu(double r, double Rb) {
  if (r <= Rb) return 0.0;
  // -sqrt(1 - Rb^2 / r^2) = -sqrt((r - Rb)(r + Rb)) / r
  return -std::sqrt((r - Rb) * (r + Rb)) / r;
}

bool enterAtmosphere(double r, double mu, double Rt, double& t_entry, double& r_entry,
                     double& mu_entry) {
  if (r <= Rt) {
    t_entry = 0;
    r_entry = r;
    mu_entry = mu;
    return true;
  }
  const SphereHit hit = intersectSphere(r, mu, Rt);
  if (!hit.hit || hit.t_far < 0) return false;
  t_entry = std::max(hit.t_near, 0.0);
  r_entry = Rt;
  mu_entry = std::clamp((r * mu + t_entry) / Rt, -1.0, 1.0);
  return true;
}

double radiusAt(double r, double mu, double t) {
  return std::sqrt(std::max(r * r + 2 * r * mu * t + t * t, 0.0));
}

double muAt(double r, double mu, double t) {
  const double rt = radiusAt(r, mu, t);
  return rt > 0 ? std::clamp((r * mu + t) / rt, -1.0, 1.0) : 1.0;
}

namespace vec {
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 scale(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
Vec3 along(const Vec3& o, double t, const Vec3& d) { return {o.x + t * d.x, o.y + t * d.y, o.z + t * d.z}; }
}  // namespace vec

}  // namespace sky::ref
