#include "phase_integral.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gauss_legendre.h"
#include "parallel.h"

namespace sky::ref {

namespace {
constexpr int kPsiPoints = 128;        // trapezoid points over [0, 2 pi)
constexpr double kMaxPieceWidth = 0.02;  // in mu
constexpr int kPieceGauss = 4;

// Quadrature points (mu', weight, node a, node b, hat weight of b) covering one half's
// intervals, restricted to mu' in [mu_lo, mu_hi].
struct HatPoint {
  double mu, weight;
  size_t a, b;
  double hb;
};

std::vector<HatPoint> hatPoints(const ScatteringGrid& g, size_t level, double mu_lo, double mu_hi) {
  const double r = g.radius(level);
  static const GaussLegendreRule rule = gaussLegendre(kPieceGauss);
  std::vector<HatPoint> pts;
  const size_t kh = g.nMuHalf();
  for (int half = 0; half < 2; ++half) {
    const bool ground = half == 0;
    const size_t k0 = ground ? 0 : kh;
    for (size_t k = k0; k + 1 < k0 + kh; ++k) {
      const double ma = g.muNode(level, k), mb = g.muNode(level, k + 1);
      // Nodes' own x (exact): the grid's x values.
      const double den = static_cast<double>(kh - 1);
      const double node_xa = ground ? static_cast<double>(k - k0) / den : 1 - static_cast<double>(k - k0) / den;
      const double node_xb = ground ? static_cast<double>(k + 1 - k0) / den : 1 - static_cast<double>(k + 1 - k0) / den;
      const double lo = std::max(ma, mu_lo), hi = std::min(mb, mu_hi);
      if (!(hi > lo)) continue;
      const int pieces = std::max(1, static_cast<int>(std::ceil((hi - lo) / kMaxPieceWidth)));
      for (int p = 0; p < pieces; ++p) {
        const double a = lo + (hi - lo) * p / pieces, b = lo + (hi - lo) * (p + 1) / pieces;
        for (size_t q = 0; q < rule.x.size(); ++q) {
          const double m = 0.5 * (a + b) + 0.5 * (b - a) * rule.x[q];
          const double x = g.xOf(r, m, ground);
          const double hb = std::clamp((x - node_xa) / (node_xb - node_xa), 0.0, 1.0);
          pts.push_back({m, 0.5 * (b - a) * rule.w[q], k, k + 1, hb});
        }
      }
    }
  }
  return pts;
}
}  // namespace

PhaseIntegral::PhaseIntegral(const ScatteringGrid& grid, const std::vector<PhaseFunction>& phases,
                             int threads)
    : grid_(grid), ns_(phases.size()), nr_(grid.nR()), K_(grid.nMu()), P1_(grid.nPhi()),
      W_(ns_ * nr_ * P1_ * K_ * K_, 0.0), cos_ml_(P1_ * P1_), e_(nr_) {
  const double pi = std::numbers::pi;
  for (size_t m = 0; m < P1_; ++m)
    for (size_t l = 0; l < P1_; ++l) cos_ml_[m * P1_ + l] = std::cos(static_cast<double>(m) * grid.phi(l));
  // Trapezoid over psi in [0, 2 pi): by symmetry q = 0 and q = N/2 once, the others twice.
  const size_t nq = kPsiPoints / 2 + 1;
  std::vector<double> cpsi(nq), wpsi(nq), cos_mpsi(P1_ * nq);
  for (size_t q = 0; q < nq; ++q) {
    const double psi = 2 * pi * static_cast<double>(q) / kPsiPoints;
    cpsi[q] = std::cos(psi);
    wpsi[q] = (q == 0 || q + 1 == nq ? 1.0 : 2.0) * 2 * pi / kPsiPoints;
    for (size_t m = 0; m < P1_; ++m) cos_mpsi[m * nq + q] = std::cos(static_cast<double>(m) * psi);
  }
  parallelFor(nr_ * K_, threads, [&](size_t idx) {
    const size_t i = idx / K_, k = idx % K_;
    const double mu = grid.muNode(i, k), s = std::sqrt(std::max(1 - mu * mu, 0.0));
    const auto pts = hatPoints(grid, i, -1.0, 1.0);
    std::vector<double> pq(nq), G(P1_);
    for (size_t sidx = 0; sidx < ns_; ++sidx) {
      for (const HatPoint& h : pts) {
        const double s2 = std::sqrt(std::max(1 - h.mu * h.mu, 0.0));
        const double a = mu * h.mu, b = s * s2;
        for (size_t q = 0; q < nq; ++q) pq[q] = wpsi[q] * evalPhase(phases[sidx], a + b * cpsi[q]);
        for (size_t m = 0; m < P1_; ++m) {
          double g = 0;
          const double* c = &cos_mpsi[m * nq];
          for (size_t q = 0; q < nq; ++q) g += pq[q] * c[q];
          G[m] = g * h.weight;
        }
        for (size_t m = 0; m < P1_; ++m) {
          w(sidx, i, m, k, h.a) += (1 - h.hb) * G[m];
          w(sidx, i, m, k, h.b) += h.hb * G[m];
        }
      }
    }
  });
  for (size_t i = 0; i < nr_; ++i) {
    e_[i].assign(K_, 0.0);
    // E = integral_0^1 dmu mu integral_0^{2pi} dphi L = 2 pi integral_0^1 mu a_0(mu) dmu.
    for (const HatPoint& h : hatPoints(grid, i, 0.0, 1.0)) {
      e_[i][h.a] += 2 * pi * h.weight * h.mu * (1 - h.hb);
      e_[i][h.b] += 2 * pi * h.weight * h.mu * h.hb;
    }
  }
}

void PhaseIntegral::apply(size_t i, const double* L, size_t nl, double* I) const {
  const size_t P = P1_ - 1;
  std::vector<double> A(P1_ * K_), B(P1_ * K_);
  for (size_t wl = 0; wl < nl; ++wl) {
    // DCT-I: a_m = (2/P) sum''_l L_l cos(m l pi / P), halved for m = 0 and m = P.
    for (size_t k = 0; k < K_; ++k)
      for (size_t m = 0; m < P1_; ++m) {
        double sum = 0;
        for (size_t l = 0; l < P1_; ++l) {
          const double wt = (l == 0 || l == P) ? 0.5 : 1.0;
          sum += wt * L[(k * P1_ + l) * nl + wl] * cos_ml_[m * P1_ + l];
        }
        A[m * K_ + k] = sum * (2.0 / static_cast<double>(P)) * ((m == 0 || m == P) ? 0.5 : 1.0);
      }
    for (size_t s = 0; s < ns_; ++s) {
      for (size_t m = 0; m < P1_; ++m) {
        const double* Wm = &W_[(((s * nr_ + i) * P1_ + m) * K_) * K_];
        const double* a = &A[m * K_];
        for (size_t k = 0; k < K_; ++k) {
          double sum = 0;
          const double* row = Wm + k * K_;
          for (size_t kk = 0; kk < K_; ++kk) sum += row[kk] * a[kk];
          B[m * K_ + k] = sum;
        }
      }
      for (size_t k = 0; k < K_; ++k)
        for (size_t l = 0; l < P1_; ++l) {
          double sum = 0;
          for (size_t m = 0; m < P1_; ++m) sum += B[m * K_ + k] * cos_ml_[m * P1_ + l];
          I[((k * P1_ + l) * ns_ + s) * nl + wl] = sum;
        }
    }
  }
}

double PhaseIntegral::upperIrradiance(size_t i, const double* L, size_t nl, size_t wl) const {
  const size_t P = P1_ - 1;
  double E = 0;
  for (size_t k = 0; k < K_; ++k) {
    if (e_[i][k] == 0) continue;
    double a0 = 0;
    for (size_t l = 0; l < P1_; ++l) a0 += ((l == 0 || l == P) ? 0.5 : 1.0) * L[(k * P1_ + l) * nl + wl];
    E += e_[i][k] * a0 / static_cast<double>(P);
  }
  return E;
}

double PhaseIntegral::normalisation(size_t s, size_t i, size_t k) const {
  double sum = 0;
  for (size_t kk = 0; kk < K_; ++kk) sum += W_[(((s * nr_ + i) * P1_ + 0) * K_ + k) * K_ + kk];
  return sum;
}

}  // namespace sky::ref
