// Nelder-Mead against minima known in closed form: what the colour fit (fitChannelToCiede2000)
// relies on to be a minimum and not where the simplex happened to stop.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sky/model/nelder_mead.h"

namespace sky::model {
namespace {

TEST(NelderMead, FindsTheRosenbrockMinimum) {
  // f = (1 - x)^2 + 100 (y - x^2)^2: the curved valley, minimum 0 at (1, 1).
  auto f = [](const std::vector<double>& v) {
    return (1 - v[0]) * (1 - v[0]) + 100 * (v[1] - v[0] * v[0]) * (v[1] - v[0] * v[0]);
  };
  NelderMeadOptions o;
  o.x_tolerance = 1e-10;
  o.f_tolerance = 1e-16;
  const NelderMeadResult r = minimiseNelderMead(f, {-1.2, 1.0}, o);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1.0, 1e-7);
  EXPECT_NEAR(r.x[1], 1.0, 1e-7);
  EXPECT_LT(r.value, 1e-14);
}

TEST(NelderMead, FindsTheMinimumOfAnIllScaledQuadraticInNineVariables) {
  // sum_i w_i (x_i - c_i)^2 + 0.2 (x_0 - c_0)(x_1 - c_1), weights over three decades (positive
  // definite): the size, scaling and coupling of the 3x3 colour fit. Minimum 0 at c.
  const std::vector<double> c = {0.3, -0.2, 0.1, 0.05, -0.4, 0.25, 0.0, 0.15, -0.1};
  auto f = [&](const std::vector<double>& x) {
    double s = 0.2 * (x[0] - c[0]) * (x[1] - c[1]);
    for (size_t i = 0; i < x.size(); ++i) s += std::pow(10.0, static_cast<double>(i % 4) - 1) * (x[i] - c[i]) * (x[i] - c[i]);
    return s;
  };
  NelderMeadOptions o;
  o.x_tolerance = 1e-9;
  o.f_tolerance = 1e-18;
  o.max_evaluations = 100000;
  const NelderMeadResult r = minimiseNelderMead(f, std::vector<double>(9, 0.0), o);
  EXPECT_TRUE(r.converged) << r.evaluations;
  for (size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(r.x[i], c[i], 1e-6) << i;
}

TEST(NelderMead, ReportsAnUnconvergedRunAndNeverPicksANanVertex) {
  // NaN left of 0, minimum at 2: the NaN vertices lose to every finite one.
  auto f = [](const std::vector<double>& x) { return x[0] < 0 ? std::nan("") : (x[0] - 2) * (x[0] - 2); };
  const NelderMeadResult ok = minimiseNelderMead(f, {0.01});
  EXPECT_TRUE(ok.converged);
  EXPECT_NEAR(ok.x[0], 2.0, 1e-6);
  NelderMeadOptions few;
  few.max_evaluations = 5;
  const NelderMeadResult r = minimiseNelderMead(f, {0.01}, few);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(std::isfinite(r.value));
  EXPECT_THROW(minimiseNelderMead(f, {}), std::invalid_argument);
}

}  // namespace
}  // namespace sky::model
