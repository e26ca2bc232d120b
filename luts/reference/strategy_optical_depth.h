#pragma once
// The optical depth tau(ta, tb) = integral sigma_t(o + t d) dt and its inverse, "exactly": closed
// forms where the medium has them (Medium::closedFormOpticalDepth / closedFormInverse), else
// adaptive Gauss-Kronrod (G7-K15 nodes of adaptive_quadrature.h, local bisection until
// |K15 - G7| <= max(rel_tol |K15|, abs_tol)) over Medium::quadraturePieces. The inverse is the
// first t with tau(ta, t) = target: pieces are summed until the target falls inside one, then a
// safeguarded Newton iteration (f' = sigma_t) brackets it to |f| <= 1e-10 max(1, target).
// Both stop once tau > tau_stop: the light beyond is darker than exp(-tau_stop).
#include "strategy_medium.h"

namespace sky::ref::strategy {

struct QuadratureOptions {
  double rel_tol = 1e-8;
  double abs_tol = 1e-10;  // optical depth
  double tau_stop = 50;    // exp(-50) = 2e-22
};

// tau over [ta, tb], or a value > tau_stop once it exceeds tau_stop.
double opticalDepth(const Medium& m, const Ray& ray, double ta, double tb, TrackStats& stats,
                    const QuadratureOptions& opt = {});
// First t in [ta, tb] with tau(ta, t) = target; +infinity if tau(ta, tb) < target.
double invertOpticalDepth(const Medium& m, const Ray& ray, double ta, double tb, double target, TrackStats& stats,
                          const QuadratureOptions& opt = {});
// Adaptive G7-K15 of sigma_t over one interval (no piece cutting).
double integrateSigmaT(const Medium& m, const Ray& ray, double a, double b, TrackStats& stats,
                       const QuadratureOptions& opt = {});

}  // namespace sky::ref::strategy
