#pragma once
// The sun as a uniform disc of angular radius alpha. Quantities that depend on the sun direction
// only through the zenith angle of the light (transmittance to the top, the ground's cosine) are
// averaged over the disc:
//   <f> = 1/(pi alpha^2) integral_disc f(mu'(y)) dA,  mu'(y) = cos(theta_s - y),
// where y is a disc point's offset towards the zenith. With y = alpha sin(theta) the chord weight
// 2 sqrt(alpha^2 - y^2) dy / (pi alpha^2) becomes (2/pi) cos^2(theta) dtheta, smooth on
// [-pi/2, pi/2], so a Gauss-Legendre rule converges fast; disc points below the horizon seen from
// the point (zenith angle > acos(mu_horizon)) are occluded by the planet, so the integral starts
// at the occlusion edge and the partial disc at sunset is exact up to the rule.
// A disc point offset sideways by x has mu' lower by ~mu_s x^2 / 2 <= 1.1e-5 mu_s for the sun;
// that term is dropped (its effect on a transmittance is < 1e-5 relative).
// Where the disc centre is more than kDiscFarFromHorizon above the horizon, f varies so slowly
// across the disc that <f> = f(mu_s) (1 + O(alpha^2 f''/8f) < 1e-4); there the centre is used.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "gauss_legendre.h"

namespace sky::ref {

inline constexpr double kDiscFarFromHorizon = 0.35;  // rad (20 degrees)
inline constexpr int kDiscRuleOrder = 16;

// out[0..n) = <f>, where f(mu', values) writes n values for a disc point at cosine mu'.
template <class F>
void averageOverSunDisc(double mu_s, double alpha, double mu_horizon, size_t n, F&& f, double* out) {
  std::fill(out, out + n, 0.0);
  const double theta_s = std::acos(std::clamp(mu_s, -1.0, 1.0));
  const double elevation = std::acos(std::clamp(mu_horizon, -1.0, 1.0)) - theta_s;
  if (elevation > kDiscFarFromHorizon) {
    f(mu_s, out);
    return;
  }
  if (elevation <= -alpha) return;  // whole disc below the horizon
  static const GaussLegendreRule rule = gaussLegendre(kDiscRuleOrder);
  const double th_lo = std::asin(std::clamp(-elevation / alpha, -1.0, 1.0));
  const double th_lo_clamped = std::max(th_lo, -std::numbers::pi / 2);
  const double th_hi = std::numbers::pi / 2;
  const double half = 0.5 * (th_hi - th_lo_clamped), mid = 0.5 * (th_hi + th_lo_clamped);
  std::vector<double> v(n);
  for (size_t i = 0; i < rule.x.size(); ++i) {
    const double th = mid + half * rule.x[i];
    const double w = rule.w[i] * half * (2 / std::numbers::pi) * std::cos(th) * std::cos(th);
    const double y = alpha * std::sin(th);
    f(std::cos(theta_s - y), v.data());
    for (size_t k = 0; k < n; ++k) out[k] += w * v[k];
  }
}

}  // namespace sky::ref
