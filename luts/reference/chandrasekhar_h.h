#pragma once
// Chandrasekhar's H-function for isotropic scattering with single-scattering albedo omega
// (Radiative Transfer, 1950, ch. V), and what follows from it for a semi-infinite medium.
#include <vector>

namespace sky::ref {

class ChandrasekharH {
 public:
  // Solves 1/H(mu) = sqrt(1 - omega) + (omega/2) integral_0^1 mu' H(mu') / (mu + mu') dmu'
  // (the form equivalent to H = 1 + (omega/2) mu H integral H(mu')/(mu + mu') dmu' that stays
  // well conditioned as omega -> 1) by fixed-point iteration on a graded Gauss-Legendre grid.
  explicit ChandrasekharH(double albedo);
  double operator()(double mu) const;  // Nystrom interpolation: the same equation at any mu
  // Plane albedo of a semi-infinite isotropic medium: A(mu0) = 1 - H(mu0) sqrt(1 - omega).
  double planeAlbedo(double mu0) const;
  double albedo() const { return albedo_; }

 private:
  double albedo_;
  std::vector<double> x_, w_, h_;  // nodes in (0,1), weights, H at the nodes
};

}  // namespace sky::ref
