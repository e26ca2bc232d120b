// The engine's closed-form Legendre moments of the atmosphere phase functions
// (engine/src/atmosphere/phase_moments.cpp) against the reference's phase functions integrated
// numerically: lambda_l = 2 pi int p(t) P_l(t) dt by 2048-node Gauss-Legendre.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "atmosphere/phase_moments.h"
#include "reference/gauss_legendre.h"
#include "reference/phase.h"

namespace sky {
namespace {

double legendre(int l, double t) {
  return l == 0 ? 1.0 : l == 1 ? t : l == 2 ? 0.5 * (3 * t * t - 1) : 0.5 * (5 * t * t * t - 3 * t);
}

double quadratureMoment(const model::PhaseFunction& p, int l) {
  static const ref::GaussLegendreRule rule = ref::gaussLegendre(2048);
  double sum = 0;
  for (size_t i = 0; i < rule.x.size(); ++i) sum += rule.w[i] * ref::evalPhase(p, rule.x[i]) * legendre(l, rule.x[i]);
  return 2 * std::numbers::pi * sum;
}

model::PhaseFunction phase(model::PhaseFunction::Kind k, double g = 0, double g_back = 0, double w = 1) {
  model::PhaseFunction p;
  p.kind = k;
  p.g = g;
  p.g_back = g_back;
  p.weight = w;
  return p;
}

TEST(PhaseMoments, ClosedFormsMatchTheReferenceQuadrature) {
  using K = model::PhaseFunction::Kind;
  const model::PhaseFunction cases[] = {phase(K::Uniform),           phase(K::Rayleigh),
                                        phase(K::HenyeyGreenstein, 0.8), phase(K::HenyeyGreenstein, -0.3),
                                        phase(K::CornetteShanks, 0.8), phase(K::CornetteShanks, 0.7),
                                        phase(K::CornetteShanks, -0.5), phase(K::TwoLobeHG, 0.8, -0.3, 0.7)};
  for (const model::PhaseFunction& p : cases) {
    const std::array<double, 4> m = phaseLegendreMoments(p);
    for (int l = 0; l < 4; ++l) {
      EXPECT_NEAR(m[static_cast<size_t>(l)], quadratureMoment(p, l), 1e-9)
          << model::phaseName(p.kind) << " g " << p.g << " l " << l;
    }
  }
}

TEST(PhaseMoments, DropletsAreRefusedWithTheSupportedKinds) {
  model::PhaseFunction p;
  p.kind = model::PhaseFunction::Kind::JendersieDeon;
  p.diameter_um = 20;
  EXPECT_THROW(phaseLegendreMoments(p), std::invalid_argument);
}

}  // namespace
}  // namespace sky
