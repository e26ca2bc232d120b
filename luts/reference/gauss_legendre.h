#pragma once
// Gauss-Legendre quadrature nodes and weights on [-1, 1], computed once per order by Newton's
// method on P_n (Golub-Welsch accuracy, ~1e-15). Used where an integrand is smooth enough that a
// fixed rule converges to round-off (phase-function CDFs at small |g|, Chandrasekhar's H).
#include <vector>

namespace sky::ref {

struct GaussLegendreRule {
  std::vector<double> x, w;  // ascending nodes in (-1, 1), positive weights summing to 2
};

GaussLegendreRule gaussLegendre(int n);

}  // namespace sky::ref
