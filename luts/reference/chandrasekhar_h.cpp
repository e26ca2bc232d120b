#include "chandrasekhar_h.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gauss_legendre.h"

namespace sky::ref {

// The kernel mu'/(mu + mu') is nearly singular at mu = mu' = 0, so the nodes are graded: 24-point
// Gauss-Legendre on each of [0, 1e-6], [1e-6, 1e-5], ..., [0.1, 1] (geometric panels). The
// integrand is then smooth on every panel relative to its length.
ChandrasekharH::ChandrasekharH(double albedo) : albedo_(albedo) {
  if (!(albedo >= 0 && albedo <= 1))
    throw std::invalid_argument("albedo must be in [0, 1], got " + std::to_string(albedo));
  const GaussLegendreRule rule = gaussLegendre(24);
  double lo = 0;
  for (int p = -6; p <= 0; ++p) {
    const double hi = std::pow(10.0, p);
    for (size_t i = 0; i < rule.x.size(); ++i) {
      x_.push_back(lo + (hi - lo) * 0.5 * (rule.x[i] + 1));
      w_.push_back((hi - lo) * 0.5 * rule.w[i]);
    }
    lo = hi;
  }
  h_.assign(x_.size(), 1.0);
  const double root = std::sqrt(1 - albedo);
  // The map T(H) = 1/(sqrt(1-omega) + (omega/2) integral ...) has, at omega = 1, an eigenvalue
  // -1 along the scale of H (T(cH) = T(H)/c), so plain iteration oscillates forever. Its
  // geometric mean with the previous iterate, H <- sqrt(H T(H)), removes that mode and keeps the
  // same fixed point. Stop at 1e-15 relative change.
  std::vector<double> next(h_.size());
  for (int iter = 0; iter < 200000; ++iter) {
    double change = 0;
    for (size_t i = 0; i < x_.size(); ++i) {
      double s = 0;
      for (size_t j = 0; j < x_.size(); ++j) s += w_[j] * x_[j] * h_[j] / (x_[i] + x_[j]);
      next[i] = std::sqrt(h_[i] / (root + 0.5 * albedo * s));
      change = std::max(change, std::abs(next[i] - h_[i]) / next[i]);
    }
    h_.swap(next);
    if (change < 1e-15) break;
  }
}

double ChandrasekharH::operator()(double mu) const {
  if (!(mu >= 0 && mu <= 1)) throw std::invalid_argument("H(mu): mu must be in [0, 1]");
  double s = 0;
  for (size_t j = 0; j < x_.size(); ++j) s += w_[j] * x_[j] * h_[j] / (mu + x_[j]);
  return 1 / (std::sqrt(1 - albedo_) + 0.5 * albedo_ * s);
}

double ChandrasekharH::planeAlbedo(double mu0) const {
  return 1 - (*this)(mu0) * std::sqrt(1 - albedo_);
}

}  // namespace sky::ref
