#pragma once
// One piece [t0, t1] of a ray on which a non-negative coefficient f(t) (a density rho, or an
// extinction sigma_t in m^-1) lies between two exponential envelopes,
//   f_lo(t) = lo0 exp(-c_lo (t - t0)) <= f(t) <= f_hi(t) = hi0 exp(-c_hi (t - t0))   (c = 0: constant),
// and what every tracker does with such a piece: integrate an envelope in closed form, and draw
// the tentative collisions of the majorant process (the Poisson process of rate f_hi, pbrt-v4's
// SampleT_maj) by inverting its optical depth. The atmosphere trackers (delta_tracking.h) and
// the strategy estimators (strategy_tracking.h) both walk these segments.
#include <cmath>
#include <limits>

#include "rng.h"

namespace sky::ref {

struct EnvelopeSegment {
  double t0 = 0, t1 = 0;
  double hi0 = 0, c_hi = 0;  // f_hi(t) = hi0 exp(-c_hi (t - t0))
  double lo0 = 0, c_lo = 0;  // f_lo(t) = lo0 exp(-c_lo (t - t0))
  bool exact = false;        // f == f_hi == f_lo on the segment: every tentative collision is real

  double hi(double t) const { return c_hi == 0 ? hi0 : hi0 * std::exp(-c_hi * (t - t0)); }
  double lo(double t) const { return c_lo == 0 ? lo0 : lo0 * std::exp(-c_lo * (t - t0)); }

  // Constant envelopes lower <= f <= upper on [from, to].
  static EnvelopeSegment constant(double from, double to, double upper, double lower = 0, bool is_exact = false) {
    return {from, to, upper, 0, lower, 0, is_exact};
  }
  // The envelopes of k f (a density's segment as the extinction sigma_t = k rho).
  EnvelopeSegment scaled(double k) const { return {t0, t1, k * hi0, c_hi, k * lo0, c_lo, exact}; }
};

// The distance s >= 0 at which the optical depth of the rate A e^{-c u} (u from the current
// point) reaches lambda:
//   integral_0^s A e^{-c u} du = (A / c)(1 - e^{-c s}) = lambda  =>  s = -ln(1 - x) / c,  x = c lambda / A;
// +infinity when x >= 1 (a decreasing rate whose whole depth stays below lambda) or A <= 0; for
// |x| < 1e-8 the series s = (lambda / A)(1 + x / 2 + x^2 / 3), free of the cancellation.
inline double invertMajorantDepth(double A, double c, double lambda) {
  if (!(A > 0)) return std::numeric_limits<double>::infinity();
  const double x = c * lambda / A;
  if (std::abs(x) < 1e-8) return lambda / A * (1 + x * (0.5 + x / 3));
  if (x >= 1) return std::numeric_limits<double>::infinity();
  return -std::log1p(-x) / c;
}

// integral_0^L a e^{-c u} du = a (1 - e^{-c L}) / c, written with expm1 (a L for |c L| < 1e-12).
inline double envelopeIntegral(double a, double c, double L) {
  if (std::abs(c * L) < 1e-12) return a * L;
  return -a * std::expm1(-c * L) / c;
}

// The tentative collisions on (t0, t1) of the Poisson process whose rate decays as e^{-c t}
// (rate(t): its value at t, m^-1 or per unit of t). From t each step draws one uniform xi and
// moves to t + invertMajorantDepth(rate(t), c, -ln(1 - xi)); the process is memoryless, so the
// next segment restarts it where this one ends. event(t) is called at each collision before t1
// and returns true to stop there. Returns the t where it stopped, or +infinity past t1.
template <class Rate, class Event>
double majorantProcess(double t0, double t1, double c, Rate&& rate, Rng& rng, Event&& event) {
  double t = t0;
  for (;;) {
    t += invertMajorantDepth(rate(t), c, -std::log1p(-rng.uniform()));
    if (!(t < t1)) return std::numeric_limits<double>::infinity();
    if (event(t)) return t;
  }
}

}  // namespace sky::ref
