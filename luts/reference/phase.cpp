#include "phase.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gauss_legendre.h"

namespace sky::ref {
namespace {

constexpr double kInv4Pi = 0.25 * std::numbers::inv_pi;

double clampCos(double mu) { return std::clamp(mu, -1.0, 1.0); }

// 1 + g^2 - 2 g mu written as a sum of non-negative terms, so that it keeps full relative
// precision at the forward peak (g -> 1, mu -> 1) and the backward one (g -> -1, mu -> -1),
// where the naive form cancels to (1 - g)^2 ~ 1e-8.
double hgDenominator(double g, double mu) {
  return g >= 0 ? (1 - g) * (1 - g) + 2 * g * (1 - mu) : (1 + g) * (1 + g) - 2 * g * (1 + mu);
}

// Henyey-Greenstein: p = 1/(4 pi) (1 - g^2) / (1 + g^2 - 2 g mu)^{3/2}.
double evalHG(double g, double mu) {
  const double d = hgDenominator(g, mu);
  return kInv4Pi * (1 - g) * (1 + g) / (d * std::sqrt(d));
}

// The HG inverse CDF in the cumulative variable v in [0,1] (v = 0 at mu = -1). With
// D = 1 - g + 2 g v, the exact identities
//   1 - mu = 2 (1 - g)^2 (1 - v)(1 + g v) / D^2,   1 + mu = 2 (1 + g)^2 v (1 - g + g v) / D^2
// have no cancellation for any g in (-1,1) (they reduce to mu = 2v - 1 at g = 0); we take mu
// from whichever of the two is smaller, so mu near +-1 keeps its relative distance to the pole.
double hgCosFromCdf(double g, double v) {
  const double D = 1 - g + 2 * g * v;
  const double one_minus = 2 * (1 - g) * (1 - g) * (1 - v) * (1 + g * v) / (D * D);
  if (one_minus <= 1) return clampCos(1 - one_minus);
  const double one_plus = 2 * (1 + g) * (1 + g) * v * (1 - g + g * v) / (D * D);
  return clampCos(one_plus - 1);
}

// Draine's normalisation N = 1 + alpha (1 + 2 g^2)/3 = 1 + alpha E_HG[mu^2].
double draineNorm(double g, double alpha) { return 1 + alpha * (1 + 2 * g * g) / 3; }

// Phi(v) = integral_0^v mu(v')^2 dv' = integral_{-1}^{mu(v)} mu'^2 p_HG(mu') dmu' (the second
// moment of HG accumulated up to mu). Substituting s = sqrt(1 + g^2 - 2 g mu) (s = (1-g^2)/D):
//   Phi = (1 - g^2)/(8 g^3) (s1 - s) B,  B = A^2/(s s1) - 2A + (s1^2 + s1 s + s^2)/3,
// with A = 1 + g^2, s1 = 1 + g and s1 - s = 2 g v (1 + g)/D, hence
//   Phi = (1 - g^2)(1 + g) v B / (4 g^2 D).
// B cancels like g^2 as g -> 0 (relative error ~ 1e-16/g^2), so for |g| < 0.1 we integrate
// mu(v)^2 by a 12-point Gauss-Legendre rule instead: mu(v) is rational with its only pole at
// D = 0, |v| >= 4.5 away from [0,1], so the rule's error is below (19.9)^-24 ~ 1e-31.
double draineSecondMomentCdf(double g, double v) {
  if (std::abs(g) >= 0.1) {
    const double D = 1 - g + 2 * g * v;
    const double s = (1 - g) * (1 + g) / D;
    const double s1 = 1 + g;
    const double A = 1 + g * g;
    const double B = A * A / (s * s1) - 2 * A + (s1 * s1 + s1 * s + s * s) / 3;
    return (1 - g) * (1 + g) * (1 + g) * v * B / (4 * g * g * D);
  }
  static const GaussLegendreRule rule = gaussLegendre(12);
  double sum = 0;
  for (size_t i = 0; i < rule.x.size(); ++i) {
    const double mu = hgCosFromCdf(g, 0.5 * v * (rule.x[i] + 1));
    sum += rule.w[i] * mu * mu;
  }
  return 0.5 * v * sum;
}

// Rayleigh, p = 3/(16 pi)(1 + mu^2): CDF F(mu) = (mu^3 + 3 mu + 4)/8, so F = u solves the
// depressed cubic mu^3 + 3 mu - 4 z = 0 with z = 2u - 1. Cardano with the identity that the two
// cube roots multiply to -1: mu = w - 1/w, w = cbrt(2z + sqrt(4z^2 + 1)); evaluated for |z| and
// mirrored, so the sum never cancels between two large terms.
double sampleRayleighCos(double u) {
  const double z = 2 * u - 1;
  const double az = std::abs(z);
  const double w = std::cbrt(2 * az + std::sqrt(4 * az * az + 1));
  return clampCos(std::copysign(w - 1 / w, z));
}

}  // namespace


double evalDraine(double g, double alpha, double cos_theta) {
  const double mu = clampCos(cos_theta);
  return evalHG(g, mu) * (1 + alpha * mu * mu) / draineNorm(g, alpha);
}

// Exact inverse CDF of Draine's function. In HG's cumulative variable v the Draine CDF is
//   F(v) = (v + alpha Phi(v)) / N,   F'(v) = (1 + alpha mu(v)^2) / N in [1/N, (1 + alpha)/N],
// a smooth monotone map with bounded slope, so a safeguarded Newton iteration on F(v) = u
// converges to round-off in a few steps; mu then follows from the stable HG map above.
double sampleDraineCos(double g, double alpha, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (alpha == 0) return hgCosFromCdf(g, u);
  const double N = draineNorm(g, alpha);
  double lo = 0, hi = 1, v = u;
  for (int iter = 0; iter < 200; ++iter) {
    const double mu = hgCosFromCdf(g, v);
    const double f = (v + alpha * draineSecondMomentCdf(g, v)) / N - u;
    if (f == 0) break;
    (f > 0 ? hi : lo) = v;
    const double slope = (1 + alpha * mu * mu) / N;
    double next = v - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - v) <= 4.5e-16 * v || hi - lo <= 4.5e-16 * hi;
    v = next;
    if (done) break;
  }
  return hgCosFromCdf(g, v);
}

double evalPhase(const PhaseFunction& p, double cos_theta) {
  const double mu = clampCos(cos_theta);
  switch (p.kind) {
    case PhaseFunction::Kind::Uniform:
      return kInv4Pi;
    case PhaseFunction::Kind::Rayleigh:
      return 3.0 / (16.0 * std::numbers::pi) * (1 + mu * mu);
    case PhaseFunction::Kind::HenyeyGreenstein:
      return evalHG(p.g, mu);
    case PhaseFunction::Kind::CornetteShanks:
      // 3/(8 pi) (1 - g^2)(1 + mu^2) / ((2 + g^2)(1 + g^2 - 2 g mu)^{3/2}) = Draine, alpha = 1.
      return evalDraine(p.g, 1.0, mu);
    case PhaseFunction::Kind::TwoLobeHG:
      return p.weight * evalHG(p.g, mu) + (1 - p.weight) * evalHG(p.g_back, mu);
    case PhaseFunction::Kind::JendersieDeon: {
      const JendersieDeonFit f = jendersieDeonFit(p.diameter_um);
      return (1 - f.w_d) * evalHG(f.g_hg, mu) + f.w_d * evalDraine(f.g_d, f.alpha, mu);
    }
  }
  return 0;
}

double samplePhaseCos(const PhaseFunction& p, double u1, double u2) {
  switch (p.kind) {
    case PhaseFunction::Kind::Uniform:
      return clampCos(1 - 2 * u1);
    case PhaseFunction::Kind::Rayleigh:
      return sampleRayleighCos(u1);
    case PhaseFunction::Kind::HenyeyGreenstein:
      return hgCosFromCdf(p.g, u1);
    case PhaseFunction::Kind::CornetteShanks:
      return sampleDraineCos(p.g, 1.0, u1);
    case PhaseFunction::Kind::TwoLobeHG:
      return hgCosFromCdf(u2 < p.weight ? p.g : p.g_back, u1);
    case PhaseFunction::Kind::JendersieDeon: {
      const JendersieDeonFit f = jendersieDeonFit(p.diameter_um);
      return u2 < f.w_d ? sampleDraineCos(f.g_d, f.alpha, u1) : hgCosFromCdf(f.g_hg, u1);
    }
  }
  return 1;
}

double phasePdf(const PhaseFunction& p, double cos_theta) { return evalPhase(p, cos_theta); }



}  // namespace sky::ref
