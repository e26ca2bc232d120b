#include "atmosphere/phase_moments.h"

#include <cmath>
#include <stdexcept>

namespace sky {
namespace {

using Moments = std::array<double, 4>;
using Kind = model::PhaseFunction::Kind;

// Henyey-Greenstein: lambda_l = g^l, its generating function's defining property.
Moments hg(double g, int extra = 0) {
  Moments m{};
  for (int l = 0; l < 4; ++l) m[static_cast<size_t>(l)] = std::pow(g, l + extra);
  return m;
}

// 2 pi int t^2 P_l(t) p_HG(t) dt, from t P_l = a_l P_{l+1} + b_l P_{l-1} applied twice,
// a_l = (l + 1)/(2l + 1), b_l = l/(2l + 1):
//   t^2 P_l = a_l a_{l+1} P_{l+2} + (a_l b_{l+1} + b_l a_{l-1}) P_l + b_l b_{l-1} P_{l-2}.
double hgSecondMoment(double g, int l) {
  auto a = [](int k) { return (k + 1.0) / (2.0 * k + 1.0); };
  auto b = [](int k) { return k / (2.0 * k + 1.0); };
  double v = a(l) * a(l + 1) * std::pow(g, l + 2) + a(l) * b(l + 1) * std::pow(g, l);
  if (l >= 1) v += b(l) * a(l - 1) * std::pow(g, l);
  if (l >= 2) v += b(l) * b(l - 1) * std::pow(g, l - 2);
  return v;
}

}  // namespace

std::array<double, 4> phaseLegendreMoments(const model::PhaseFunction& p) {
  switch (p.kind) {
    case Kind::Uniform: return {1, 0, 0, 0};
    // p = 3/(16 pi)(1 + t^2): lambda_2 = (3/8) int (1 + t^2) P_2 = (3/8)(4/15).
    case Kind::Rayleigh: return {1, 0, 0.1, 0};
    case Kind::HenyeyGreenstein: return hg(p.g);
    case Kind::TwoLobeHG: {
      const Moments f = hg(p.g), b = hg(p.g_back);
      Moments m{};
      for (size_t l = 0; l < 4; ++l) m[l] = p.weight * f[l] + (1 - p.weight) * b[l];
      return m;
    }
    case Kind::CornetteShanks: {
      // p_CS = 3 (1 + t^2) / (2 (2 + g^2)) p_HG.
      const double c = 1.5 / (2 + p.g * p.g);
      Moments m{};
      for (int l = 0; l < 4; ++l) m[static_cast<size_t>(l)] = c * (std::pow(p.g, l) + hgSecondMoment(p.g, l));
      return m;
    }
    case Kind::JendersieDeon: break;
  }
  throw std::invalid_argument("phase: the GPU atmosphere supports uniform, rayleigh, hg, cornette-shanks and "
                              "two-lobe-hg");
}

}  // namespace sky
