#pragma once
// Globally adaptive Gauss-Kronrod (G7-K15) quadrature of a vector-valued integrand, used for
// optical depths (one component per medium component, all wavelengths follow from them).
// Error estimate per interval: |K15 - G7| (pessimistic: the returned K15 value is far more
// accurate); the interval with the largest scaled error is bisected until, for every component,
// the summed estimate is <= max(rel_tol |I|, abs_tol), or max_intervals is reached.
#include <algorithm>
#include <cmath>
#include <vector>

namespace sky::ref {

struct QuadratureResult {
  std::vector<double> value, error;
  int intervals = 0;
  bool converged = false;
};

namespace gk15 {
// QUADPACK's 15-point Kronrod nodes (x >= 0) and weights, and the embedded 7-point Gauss weights.
inline constexpr double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                                  0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                                  0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                                  0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
inline constexpr double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                  0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                  0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                  0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
inline constexpr double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                 0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
}  // namespace gk15

// f(t, out) writes n values at t. breaks: sorted interval ends (at least two).
template <class F>
QuadratureResult integrateAdaptive(F&& f, size_t n, const std::vector<double>& breaks,
                                   double rel_tol, double abs_tol, int max_intervals = 4000) {
  struct Interval {
    double a, b;
    std::vector<double> value, error;
  };
  std::vector<double> fx(n), fa(n), fb(n);
  auto rule = [&](double a, double b) {
    Interval iv{a, b, std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    std::vector<double> gauss(n, 0.0);
    f(c, fx.data());
    for (size_t k = 0; k < n; ++k) {
      iv.value[k] = gk15::wgk[7] * fx[k];
      gauss[k] = gk15::wg[3] * fx[k];
    }
    for (int j = 0; j < 7; ++j) {
      f(c - h * gk15::xgk[j], fa.data());
      f(c + h * gk15::xgk[j], fb.data());
      for (size_t k = 0; k < n; ++k) {
        iv.value[k] += gk15::wgk[j] * (fa[k] + fb[k]);
        if (j % 2 == 1) gauss[k] += gk15::wg[j / 2] * (fa[k] + fb[k]);
      }
    }
    for (size_t k = 0; k < n; ++k) {
      iv.value[k] *= h;
      iv.error[k] = std::abs(iv.value[k] - gauss[k] * h);
    }
    return iv;
  };
  std::vector<Interval> intervals;
  for (size_t i = 0; i + 1 < breaks.size(); ++i)
    if (breaks[i + 1] > breaks[i]) intervals.push_back(rule(breaks[i], breaks[i + 1]));
  QuadratureResult out;
  out.value.assign(n, 0.0);
  out.error.assign(n, 0.0);
  for (;;) {
    std::fill(out.value.begin(), out.value.end(), 0.0);
    std::fill(out.error.begin(), out.error.end(), 0.0);
    for (const auto& iv : intervals)
      for (size_t k = 0; k < n; ++k) {
        out.value[k] += iv.value[k];
        out.error[k] += iv.error[k];
      }
    std::vector<double> tol(n);
    bool ok = true;
    for (size_t k = 0; k < n; ++k) {
      tol[k] = std::max(rel_tol * std::abs(out.value[k]), abs_tol);
      ok = ok && out.error[k] <= tol[k];
    }
    out.intervals = static_cast<int>(intervals.size());
    if (ok || intervals.empty()) {
      out.converged = true;
      return out;
    }
    if (out.intervals >= max_intervals) return out;
    size_t worst = 0;
    double worst_err = -1;
    for (size_t i = 0; i < intervals.size(); ++i) {
      double e = 0;
      for (size_t k = 0; k < n; ++k) e = std::max(e, intervals[i].error[k] / tol[k]);
      if (e > worst_err) {
        worst_err = e;
        worst = i;
      }
    }
    const double a = intervals[worst].a, b = intervals[worst].b, m = 0.5 * (a + b);
    intervals[worst] = rule(a, m);
    intervals.push_back(rule(m, b));
  }
}

}  // namespace sky::ref
