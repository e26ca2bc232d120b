#include "strategy_optical_depth.h"

#include <algorithm>
#include <cmath>

#include "adaptive_quadrature.h"

namespace sky::ref::strategy {

namespace {

// One G7-K15 panel: K15 estimate and |K15 - G7|.
void panel(const Medium& m, const Ray& ray, double a, double b, TrackStats& st, double& k15, double& err) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  const double fc = m.sigmaT(ray.at(c));
  double k = gk15::wgk[7] * fc, g = gk15::wg[3] * fc;
  for (int j = 0; j < 7; ++j) {
    const double fs = m.sigmaT(ray.at(c - h * gk15::xgk[j])) + m.sigmaT(ray.at(c + h * gk15::xgk[j]));
    k += gk15::wgk[j] * fs;
    if (j % 2 == 1) g += gk15::wg[j / 2] * fs;
  }
  st.evaluations += 15;
  k15 = k * h;
  err = std::abs((k - g) * h);
}

double adaptive(const Medium& m, const Ray& ray, double a, double b, double tol, int depth, TrackStats& st,
                const QuadratureOptions& opt) {
  double k = 0, e = 0;
  panel(m, ray, a, b, st, k, e);
  if (e <= std::max(opt.rel_tol * std::abs(k), tol) || depth >= 40 || !(b - a > 1e-12 * std::abs(a) + 1e-300))
    return k;
  const double c = 0.5 * (a + b);
  return adaptive(m, ray, a, c, 0.5 * tol, depth + 1, st, opt) + adaptive(m, ray, c, b, 0.5 * tol, depth + 1, st, opt);
}

}  // namespace

double integrateSigmaT(const Medium& m, const Ray& ray, double a, double b, TrackStats& stats,
                       const QuadratureOptions& opt) {
  if (!(b > a)) return 0;
  return adaptive(m, ray, a, b, opt.abs_tol, 0, stats, opt);
}

double opticalDepth(const Medium& m, const Ray& ray, double ta, double tb, TrackStats& stats,
                    const QuadratureOptions& opt) {
  if (!(tb > ta)) return 0;
  double tau = 0;
  if (m.closedFormOpticalDepth(ray, ta, tb, tau)) return tau;
  std::vector<std::pair<double, double>> pieces;
  m.quadraturePieces(ray, ta, tb, pieces);
  for (const auto& [a, b] : pieces) {
    tau += integrateSigmaT(m, ray, a, b, stats, opt);
    if (tau > opt.tau_stop) break;
  }
  return tau;
}

double invertOpticalDepth(const Medium& m, const Ray& ray, double ta, double tb, double target, TrackStats& stats,
                          const QuadratureOptions& opt) {
  if (!(tb > ta)) return kInf;
  double t_closed = 0;
  if (m.closedFormInverse(ray, ta, tb, target, t_closed)) return t_closed;
  std::vector<std::pair<double, double>> pieces;
  m.quadraturePieces(ray, ta, tb, pieces);
  double tau = 0;
  for (const auto& [a, b] : pieces) {
    const double piece = integrateSigmaT(m, ray, a, b, stats, opt);
    if (tau + piece < target) {
      tau += piece;
      continue;
    }
    // tau(a, t) = need inside [a, b]: safeguarded Newton, f(t) = tau(a, t) - need, f' = sigma_t.
    const double need = target - tau;
    const double f_tol = 1e-10 * std::max(1.0, target);
    double lo = a, hi = b;
    double t = a + (b - a) * std::clamp(need / piece, 0.0, 1.0);
    double t_prev = a, f_prev = -need;  // f at t_prev, so f(t) is an increment from it
    for (int it = 0; it < 60; ++it) {
      const double f = f_prev + (t >= t_prev ? integrateSigmaT(m, ray, t_prev, t, stats, opt)
                                             : -integrateSigmaT(m, ray, t, t_prev, stats, opt));
      if (std::abs(f) <= f_tol || hi - lo <= 1e-13 * std::max(1.0, std::abs(hi))) return t;
      if (f < 0) {
        lo = t;
      } else {
        hi = t;
      }
      t_prev = t;
      f_prev = f;
      const double s = m.sigmaT(ray.at(t));
      ++stats.evaluations;
      double next = s > 0 ? t - f / s : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      t = next;
    }
    return t;
  }
  return kInf;
}

}  // namespace sky::ref::strategy
