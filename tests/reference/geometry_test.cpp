// Ray-sphere intersection stability: grazing rays, a camera exactly on the ground, above the top.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/geometry.h"

namespace sky::ref {
namespace {

constexpr double Rb = 6360e3, Rt = 6420e3;

TEST(Geometry, CameraOnTheGroundHitsTheGroundOnlyBelowTheHorizon) {
  EXPECT_FALSE(rayHitsGround(Rb, 0.0, Rb));     // exactly horizontal: sky
  EXPECT_TRUE(rayHitsGround(Rb, -1e-9, Rb));    // an instant below: the ground, at distance 0
  EXPECT_EQ(distanceToGround(Rb, -0.5, Rb), 0.0);
  EXPECT_FALSE(rayHitsGround(Rb, 1e-9, Rb));
  // Horizontal from the ground to the top: sqrt(Rt^2 - Rb^2).
  EXPECT_NEAR(distanceToTop(Rb, 0.0, Rt), std::sqrt(Rt * Rt - Rb * Rb), 1e-6);
  EXPECT_NEAR(distanceToTop(Rb, 1.0, Rt), Rt - Rb, 1e-9);
}

TEST(Geometry, MillimetreAboveTheGroundIsNotLostToCancellation) {
  // From h = 1 mm looking straight down the ground is 1 mm away; r^2 - Rb^2 computed naively in
  // double has an absolute error ~ 8e-3 m^2 ~ 6e-10 m of distance, well below 1 mm, but from the
  // altitude form it is exact to round-off.
  const double h = 1e-3;
  const SphereHit hit = intersectSphereFromAltitude(Rb + h, -1.0, Rb, h);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.t_near, h, 1e-12);
  EXPECT_NEAR(distanceToGround(Rb + h, -1.0, Rb), h, 1e-9);
}

TEST(Geometry, GrazingRaysAgreeWithTheTangentPointGeometry) {
  // From altitude h the horizon is at mu_h = -sqrt(1 - (Rb/r)^2), at distance sqrt(r^2 - Rb^2).
  for (double h : {1.0, 100.0, 1e4, 6e4}) {
    const double r = Rb + h;
    const double mu_h = horizonMu(r, Rb);
    EXPECT_NEAR(mu_h, -std::sqrt(2 * Rb * h + h * h) / r, 1e-15);
    EXPECT_TRUE(rayHitsGround(r, mu_h, Rb)) << h;  // tangent counts as touching
    // At tangency the distance is sqrt(disc) with disc ~ 0: a rounding error e ~ 1e-16 r^2 in
    // disc moves it by sqrt(e) ~ 0.06 m, whatever the formula; 0.1 m is that conditioning.
    EXPECT_NEAR(distanceToGround(r, mu_h, Rb), std::sqrt((r - Rb) * (r + Rb)), 0.1);
    EXPECT_FALSE(rayHitsGround(r, mu_h + 1e-6, Rb)) << h;
    EXPECT_TRUE(rayHitsGround(r, mu_h - 1e-6, Rb)) << h;
    // A ray just above the horizon reaches the top; its distance is continuous there.
    const double d0 = distanceToTop(r, mu_h, Rt), d1 = distanceToTop(r, mu_h + 1e-9, Rt);
    EXPECT_NEAR(d0, d1, 1.0);
  }
}

TEST(Geometry, CameraAboveTheTopEntersOrMisses) {
  const double r = Rt + 40e3;
  double t, re, mue;
  ASSERT_TRUE(enterAtmosphere(r, -1.0, Rt, t, re, mue));
  EXPECT_NEAR(t, 40e3, 1e-6);
  EXPECT_EQ(re, Rt);
  EXPECT_NEAR(mue, -1.0, 1e-12);
  EXPECT_FALSE(enterAtmosphere(r, 0.0, Rt, t, re, mue));   // horizontal: passes above the top
  EXPECT_FALSE(enterAtmosphere(r, 0.5, Rt, t, re, mue));   // upwards
  // Tangent to the top: mu = -sqrt(1 - (Rt / r)^2); slightly steeper enters.
  const double mu_t = -std::sqrt((r - Rt) * (r + Rt)) / r;
  EXPECT_TRUE(enterAtmosphere(r, mu_t - 1e-9, Rt, t, re, mue));
  EXPECT_NEAR(mue, 0.0, 1e-4);
  EXPECT_FALSE(enterAtmosphere(r, mu_t + 1e-6, Rt, t, re, mue));
}

TEST(Geometry, PointsAlongARay) {
  // Horizontal ray from the ground: r(t) = sqrt(Rb^2 + t^2), mu(t) = t / r(t).
  EXPECT_NEAR(radiusAt(Rb, 0, 1e5), std::sqrt(Rb * Rb + 1e10), 1e-6);
  EXPECT_NEAR(muAt(Rb, 0, 1e5), 1e5 / std::sqrt(Rb * Rb + 1e10), 1e-15);
  const SphereHit far = intersectSphere(Rb, 0.3, Rt);
  EXPECT_TRUE(far.hit);
  EXPECT_LT(far.t_near, 0.0);  // behind the origin
  EXPECT_NEAR(radiusAt(Rb, 0.3, far.t_far), Rt, 1e-6);
}

}  // namespace
}  // namespace sky::ref
