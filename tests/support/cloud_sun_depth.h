#pragma once
// The cloud layer's optical depth along the sun ray from a point at or below it, on the CPU from
// the reference's cloud field (double, 2 m midpoint steps between the ray's crossings of the
// layer's bottom and top spheres): the truth the GPU's cloud shadows are compared with.
#include <cmath>

#include "reference/cloud_field.h"

namespace sky::test {

// p in the world frame of the reference (origin on the ground, centre at (0, 0, -R)), s the unit
// direction to the sun; bottom and top of the layer above the ground, m.
inline double cloudSunOpticalDepth(const ref::CloudField& field, const ref::Vec3& p, const ref::Vec3& s, double R,
                                   double bottom, double top) {
  const ref::Vec3 c{p.x, p.y, p.z + R};
  const double r = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
  const double mu = (c.x * s.x + c.y * s.y + c.z * s.z) / r;
  const double h = r - R;
  // Distance along s to the sphere R + H (H >= h): -r mu + sqrt(r^2 mu^2 + (H - h)(2 r + H - h)).
  const auto exit = [&](double H) {
    const double dH = H - h;
    return -r * mu + std::sqrt(r * r * mu * mu + dH * (2 * r + dH));
  };
  const double u0 = exit(bottom), u1 = exit(top);
  const int steps = static_cast<int>(std::ceil((u1 - u0) / 2.0));
  const double du = (u1 - u0) / steps;
  double tau = 0;
  for (int k = 0; k < steps; ++k) {
    const double u = u0 + (k + 0.5) * du;
    tau += field.sigmaT({p.x + u * s.x, p.y + u * s.y, p.z + u * s.z}) * du;
  }
  return tau;
}

}  // namespace sky::test
