#include "gauss_legendre.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sky::ref {

// Roots of P_n by Newton from Tricomi's estimate cos(pi (i - 1/4)/(n + 1/2)); the weights are
// w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2). P_n and P_n' come from the three-term recurrence
// (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}, which is stable for |x| <= 1.
GaussLegendreRule gaussLegendre(int n) {
  if (n < 1) throw std::invalid_argument("gaussLegendre: n must be >= 1");
  GaussLegendreRule rule;
  rule.x.resize(static_cast<size_t>(n));
  rule.w.resize(static_cast<size_t>(n));
  const double dn = n;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (dn + 0.5));
    double dp = 0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = x;
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1)
      dp = dn * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.x[static_cast<size_t>(i)] = -x;
    rule.x[static_cast<size_t>(n - 1 - i)] = x;
    rule.w[static_cast<size_t>(i)] = w;
    rule.w[static_cast<size_t>(n - 1 - i)] = w;
  }
  return rule;
}

}  // namespace sky::ref
