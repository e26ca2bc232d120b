#pragma once
// The in-scattering integral of the orders solver at the grid's nodes,
//   I_s(x, w) = integral_{4 pi} p_s(w . w') L(x, w') dw',
// evaluated exactly for the grid's interpolant of L: at a node (r, mu_s) the radiance is
// represented by its values at the (mu_k, phi_l) nodes, linear in x (ScatteringGrid) between mu
// nodes and a cosine series in phi (L is even in phi):
//   L(mu', phi') = sum_{m=0}^{P} a_m(mu') cos(m phi'),  a_m from the DCT-I of the P+1 samples.
// Because p depends on phi - phi' only through cos, the azimuthal modes decouple
// (Chandrasekhar 1950, DISORT's azimuthal expansion):
//   I(mu_k, phi) = sum_m cos(m phi) sum_k' W_m[k][k'] a_m(k'),
//   W_m[k][k'] = integral dmu' hat_k'(mu') G_m(mu_k, mu'),
//   G_m(mu, mu') = integral_0^{2 pi} p(mu mu' + sqrt(1-mu^2) sqrt(1-mu'^2) cos psi) cos(m psi) dpsi.
// G_m is computed by the periodic trapezoid rule (128 points: exponentially convergent; for
// Henyey-Greenstein-like lobes the error is ~exp(-128 acosh((1+g^2)/(2g))), 1e-12 at g = 0.8),
// the mu' integral by 4-point Gauss-Legendre on pieces <= 0.02 wide inside each x interval.
// W depends on the r level (its mu nodes) and the phase function only: computed once.
#include <vector>

#include "phase.h"
#include "scattering_grid.h"

namespace sky::ref {

class PhaseIntegral {
 public:
  PhaseIntegral(const ScatteringGrid& grid, const std::vector<PhaseFunction>& phases, int threads);

  // L: radiance at level i for all (k, l) of one (i, j): L[(k * nPhi + l) * nl + w].
  // I: out[((k * nPhi + l) * nPhases + s) * nl + w].
  void apply(size_t i, const double* L, size_t nl, double* I) const;
  // Hemispherical cosine-weighted integral over mu in [0, 1] at level i:
  // E = integral_{mu>0} L mu dw = sum_k e_k a_0(k), with a_0 the azimuthal mean.
  double upperIrradiance(size_t i, const double* L, size_t nl, size_t w) const;
  // sum_k' W_0[k][k'] = integral_{4pi} p: 1 for a normalised phase (a test of the quadrature).
  double normalisation(size_t s, size_t i, size_t k) const;
  size_t phases() const { return ns_; }

 private:
  const ScatteringGrid& grid_;
  size_t ns_, nr_, K_, P1_;
  std::vector<double> W_;                    // [(((s * nr + i) * P1 + m) * K + k) * K + k']
  std::vector<double> cos_ml_;               // cos(m phi_l): [m * P1 + l]
  std::vector<std::vector<double>> e_;       // per level: cosine weights per k
  double& w(size_t s, size_t i, size_t m, size_t k, size_t kk) {
    return W_[(((s * nr_ + i) * P1_ + m) * K_ + k) * K_ + kk];
  }
};

}  // namespace sky::ref
