#pragma once
// Derivative-free minimisation of a smooth-enough function of a few variables (Nelder and Mead
// 1965, the standard coefficients: reflection 1, expansion 2, contraction 1/2, shrink 1/2), for
// fits whose objective has no usable gradient (CIEDE2000's hue terms, a p-norm over views).
// Deterministic: the same function and start give the same result.
#include <functional>
#include <vector>

namespace sky::model {

struct NelderMeadOptions {
  double initial_step = 0.05;  // the start simplex: x0 + step e_i
  double x_tolerance = 1e-9;   // converged when every vertex is within this of the best (max norm)
  double f_tolerance = 1e-12;  // and every vertex's value within this of the best
  int max_evaluations = 20000;
  int restarts = 3;  // fresh simplices from the best point (a collapsed simplex can stall)
};

struct NelderMeadResult {
  std::vector<double> x;
  double value = 0;
  int evaluations = 0;
  bool converged = false;  // the tolerances were met before max_evaluations
};

NelderMeadResult minimiseNelderMead(const std::function<double(const std::vector<double>&)>& f,
                                    const std::vector<double>& x0, const NelderMeadOptions& options = {});

}  // namespace sky::model
