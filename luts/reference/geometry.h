#pragma once
// Ray-sphere geometry of a spherical shell, in the (r, mu) form used throughout the reference:
// a ray starts at radius r (metres from the planet centre) with mu = cos(angle between the ray
// and the local up). Points on the ray: r(t) = sqrt(r^2 + 2 r mu t + t^2),
// mu(t) = (r mu + t) / r(t).
//
// Numerical stability (DESIGN.md section 9): the discriminant R^2 - r^2 (1 - mu^2) is written as
// (R - r)(R + r) + (r mu)^2, so an altitude h = r - R of a millimetre is not lost to the
// cancellation of |o|^2 - R^2; the two roots come from the stable quadratic (no difference of
// nearly equal numbers); rays within kTangentTolerance of tangency count as touching the sphere.
#include "atmosphere.h"

namespace sky::ref {

// Relative tolerance on the discriminant (in units of R^2) under which a ray is tangent.
inline constexpr double kTangentTolerance = 1e-12;

struct SphereHit {
  bool hit = false;
  double t_near = 0, t_far = 0;  // t_near <= t_far; may be negative (behind the origin)
};

// Intersections of the line r(t) with the sphere of radius R. The second form takes the
// altitude r - R from the caller, who often knows it more precisely than r - R (a camera given
// by its altitude).
SphereHit intersectSphere(double r, double mu, double R);
SphereHit intersectSphereFromAltitude(double r, double mu, double R, double altitude_above_R);

// The ray from r (bottom <= r) hits the ground sphere ahead of it.
bool rayHitsGround(double r, double mu, double bottom_radius);
// Distance to the ground along the ray (requires rayHitsGround).
double distanceToGround(double r, double mu, double bottom_radius);
// Distance to the top sphere for r <= top (the far root).
double distanceToTop(double r, double mu, double top_radius);
// mu of the horizon seen from r: the ray is tangent to the ground, -sqrt(1 - (Rb/r)^2).
double horizonMu(double r, double bottom_radius);

// Where a ray that starts above the top enters the atmosphere: returns false if it misses;
// else the distance to the entry point and the (r, mu) there.
bool enterAtmosphere(double r, double mu, double top_radius, double& t_entry, double& r_entry,
                     double& mu_entry);

// The point at distance t along the ray: radius and cosine there.
double radiusAt(double r, double mu, double t);
double muAt(double r, double mu, double t);

// Vector helpers in their own namespace: not found by argument-dependent lookup on Vec3, so they
// never collide with the estimators' own operators (mc_common.h).
namespace vec {
double dot(const Vec3& a, const Vec3& b);
double length(const Vec3& a);
Vec3 add(const Vec3& a, const Vec3& b);
Vec3 sub(const Vec3& a, const Vec3& b);
Vec3 scale(double s, const Vec3& a);
Vec3 along(const Vec3& o, double t, const Vec3& d);  // o + t d
}  // namespace vec

}  // namespace sky::ref
