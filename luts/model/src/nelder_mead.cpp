#include "sky/model/nelder_mead.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace sky::model {

namespace {

struct Simplex {
  std::vector<std::vector<double>> x;
  std::vector<double> f;
};

// One Nelder-Mead run from a fresh simplex around x0; `evaluations` counts across runs.
NelderMeadResult runOnce(const std::function<double(const std::vector<double>&)>& fn, const std::vector<double>& x0,
                         const NelderMeadOptions& o, int& evaluations) {
  const size_t n = x0.size();
  auto eval = [&](const std::vector<double>& x) {
    ++evaluations;
    const double v = fn(x);
    return std::isfinite(v) ? v : HUGE_VAL;  // a NaN vertex is never chosen over a finite one
  };
  Simplex s;
  s.x.assign(n + 1, x0);
  for (size_t i = 0; i < n; ++i) s.x[i + 1][i] += o.initial_step;
  for (const auto& x : s.x) s.f.push_back(eval(x));
  std::vector<size_t> order(n + 1);
  auto combine = [&](const std::vector<double>& a, const std::vector<double>& b, double t) {
    std::vector<double> out(n);  // a + t (b - a)
    for (size_t i = 0; i < n; ++i) out[i] = a[i] + t * (b[i] - a[i]);
    return out;
  };
  while (true) {
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return s.f[a] < s.f[b]; });
    const size_t best = order[0], worst = order[n], second = order[n - 1];
    double spread_x = 0, spread_f = 0;
    for (size_t k = 0; k <= n; ++k) {
      spread_f = std::max(spread_f, std::abs(s.f[k] - s.f[best]));
      for (size_t i = 0; i < n; ++i) spread_x = std::max(spread_x, std::abs(s.x[k][i] - s.x[best][i]));
    }
    if (spread_x <= o.x_tolerance && spread_f <= o.f_tolerance) return {s.x[best], s.f[best], evaluations, true};
    if (evaluations >= o.max_evaluations) return {s.x[best], s.f[best], evaluations, false};
    std::vector<double> centroid(n, 0.0);  // of every vertex but the worst
    for (size_t k = 0; k <= n; ++k)
      if (k != worst)
        for (size_t i = 0; i < n; ++i) centroid[i] += s.x[k][i] / static_cast<double>(n);
    const std::vector<double> reflected = combine(centroid, s.x[worst], -1.0);
    const double fr = eval(reflected);
    if (fr < s.f[best]) {
      const std::vector<double> expanded = combine(centroid, s.x[worst], -2.0);
      const double fe = eval(expanded);
      if (fe < fr) {
        s.x[worst] = expanded;
        s.f[worst] = fe;
      } else {
        s.x[worst] = reflected;
        s.f[worst] = fr;
      }
      continue;
    }
    if (fr < s.f[second]) {
      s.x[worst] = reflected;
      s.f[worst] = fr;
      continue;
    }
    // Contract towards the better of the worst vertex and its reflection.
    const bool outside = fr < s.f[worst];
    const std::vector<double> contracted = combine(centroid, outside ? reflected : s.x[worst], 0.5);
    const double fc = eval(contracted);
    if (fc < (outside ? fr : s.f[worst])) {
      s.x[worst] = contracted;
      s.f[worst] = fc;
      continue;
    }
    for (size_t k = 0; k <= n; ++k) {  // shrink towards the best
      if (k == best) continue;
      s.x[k] = combine(s.x[best], s.x[k], 0.5);
      s.f[k] = eval(s.x[k]);
    }
  }
}

}  // namespace

NelderMeadResult minimiseNelderMead(const std::function<double(const std::vector<double>&)>& f,
                                    const std::vector<double>& x0, const NelderMeadOptions& o) {
  if (x0.empty()) throw std::invalid_argument("minimiseNelderMead: no variables");
  int evaluations = 0;
  NelderMeadResult r = runOnce(f, x0, o, evaluations);
  for (int k = 0; k < o.restarts && evaluations < o.max_evaluations; ++k) {
    const NelderMeadResult again = runOnce(f, r.x, o, evaluations);
    const bool improved = again.value < r.value;
    if (improved) r = again;  // else r keeps its point and its convergence
    r.evaluations = evaluations;
    if (!improved) break;
  }
  return r;
}

}  // namespace sky::model
