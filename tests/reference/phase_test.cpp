// Phase functions: normalisation, sampling against the pdf, pdf == eval, and the ends.
#include "reference/phase.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "reference/gauss_legendre.h"
#include "reference/rng.h"

namespace sky::ref {
namespace {

using Kind = PhaseFunction::Kind;

PhaseFunction make(Kind k, double g = 0, double g_back = 0, double weight = 1, double d = 0) {
  PhaseFunction p;
  p.kind = k;
  p.g = g;
  p.g_back = g_back;
  p.weight = weight;
  p.diameter_um = d;
  return p;
}

std::vector<PhaseFunction> allCases() {
  return {make(Kind::Uniform),
          make(Kind::Rayleigh),
          make(Kind::HenyeyGreenstein, 0.0),
          make(Kind::HenyeyGreenstein, 0.05),
          make(Kind::HenyeyGreenstein, 0.76),
          make(Kind::HenyeyGreenstein, -0.6),
          make(Kind::HenyeyGreenstein, 0.9999),
          make(Kind::HenyeyGreenstein, -0.9999),
          make(Kind::CornetteShanks, 0.0),
          make(Kind::CornetteShanks, 0.03),
          make(Kind::CornetteShanks, 0.8),
          make(Kind::CornetteShanks, -0.5),
          make(Kind::CornetteShanks, 0.9999),
          make(Kind::TwoLobeHG, 0.9, -0.3, 0.7),
          make(Kind::TwoLobeHG, 0.9999, -0.9999, 0.5),
          make(Kind::JendersieDeon, 0, 0, 1, 0.3),
          make(Kind::JendersieDeon, 0, 0, 1, 2.0),
          make(Kind::JendersieDeon, 0, 0, 1, 5.0),
          make(Kind::JendersieDeon, 0, 0, 1, 20.0),
          make(Kind::JendersieDeon, 0, 0, 1, 50.0)};
}

std::string label(const PhaseFunction& p) {
  return phaseName(p.kind) + " g=" + std::to_string(p.g) + " d=" + std::to_string(p.diameter_um);
}

// 2 pi integral_{-1}^{1} p(mu) dmu. The forward (and backward) peak of width
// (1-|g|)^2/(2|g|) in mu is resolved by substituting mu = 1 - exp(t) on (0, 1] and
// mu = -1 + exp(t) on [-1, 0]: dmu = exp(t) dt and the peak becomes a smooth bump in t of O(1)
// width; the t range [-60, 0] is cut into unit panels, each with 32-point Gauss-Legendre, and
// the left-out piece (|1 -+ mu| < e^-60) is far below 1e-12 for |g| <= 0.9999.
double sphereIntegral(const PhaseFunction& p) {
  static const GaussLegendreRule rule = gaussLegendre(32);
  double sum = 0;
  for (int panel = -60; panel < 0; ++panel) {
    for (size_t i = 0; i < rule.x.size(); ++i) {
      const double t = panel + 0.5 * (rule.x[i] + 1);
      const double e = std::exp(t) * 0.5 * rule.w[i];  // |dmu| including the panel half-width
      sum += e * (evalPhase(p, 1 - std::exp(t)) + evalPhase(p, -1 + std::exp(t)));
    }
  }
  // 1 - e^t for t in [-60, 0] spans [0, 1 - e^-60] and -1 + e^t spans [-1 + e^-60, 0]: the two
  // halves cover [-1, 1] once.
  return 2 * std::numbers::pi * sum;
}

TEST(Phase, IntegratesToOne) {
  for (const PhaseFunction& p : allCases()) {
    EXPECT_NEAR(sphereIntegral(p), 1.0, 1e-6) << label(p);
  }
}

TEST(Phase, PdfEqualsEvalAndEndsAreFinite) {
  for (const PhaseFunction& p : allCases()) {
    for (double mu : {-1.0 - 1e-12, -1.0, -0.3, 0.0, 0.7, 1.0, 1.0 + 1e-12}) {
      const double v = evalPhase(p, mu);
      EXPECT_TRUE(std::isfinite(v) && v > 0) << label(p) << " mu=" << mu;
      EXPECT_EQ(v, phasePdf(p, mu)) << label(p);
    }
    // Rounding outside [-1, 1] is clamped: the value equals that at the end.
    EXPECT_EQ(evalPhase(p, 1.0 + 1e-12), evalPhase(p, 1.0)) << label(p);
    EXPECT_EQ(evalPhase(p, -1.0 - 1e-12), evalPhase(p, -1.0)) << label(p);
  }
  // The forward peak of HG at g = 0.9999 is (1+g)/(4 pi (1-g)^2) ~ 1.59e7: huge but finite and
  // accurate (the naive 1 + g^2 - 2g form would lose ~8 digits here).
  const double g = 0.9999;
  EXPECT_NEAR(evalPhase(make(Kind::HenyeyGreenstein, g), 1.0) /
                  ((1 + g) / (4 * std::numbers::pi * (1 - g) * (1 - g))),
              1.0, 1e-12);
}

TEST(Phase, RayleighAndCornetteShanksClosedForms) {
  const double mu = 0.37;
  EXPECT_NEAR(evalPhase(make(Kind::Rayleigh), mu), 3 / (16 * std::numbers::pi) * (1 + mu * mu),
              1e-15);
  const double g = 0.8;
  const double cs = 3 / (8 * std::numbers::pi) * (1 - g * g) * (1 + mu * mu) /
                    ((2 + g * g) * std::pow(1 + g * g - 2 * g * mu, 1.5));
  EXPECT_NEAR(evalPhase(make(Kind::CornetteShanks, g), mu) / cs, 1.0, 1e-13);
}

// Chi-square goodness of fit of samplePhaseCos against the pdf. Bins are equal in
// t = sin(theta/2) = sqrt((1 - mu)/2), which widens the forward peak; expected counts integrate
// the pdf over each bin by composite Gauss-Legendre. Adjacent bins are merged until each expects
// >= 5 counts (the usual validity condition of the chi^2 approximation). The critical value is
// the 0.999 quantile of chi^2 with k = bins - 1 degrees of freedom by Wilson-Hilferty,
// k (1 - 2/(9k) + 3.0902 sqrt(2/(9k)))^3: a correct sampler fails with probability ~1e-3 at a
// random seed (the seed here is fixed, so the test is deterministic).
double binProbability(const PhaseFunction& p, double a, double b) {
  static const GaussLegendreRule rule = gaussLegendre(24);
  double sum = 0;
  const int pieces = 64;
  for (int k = 0; k < pieces; ++k) {
    const double lo = a + (b - a) * k / pieces, hi = a + (b - a) * (k + 1) / pieces;
    for (size_t i = 0; i < rule.x.size(); ++i) {
      const double mu = 0.5 * (lo + hi) + 0.5 * (hi - lo) * rule.x[i];
      sum += 0.5 * (hi - lo) * rule.w[i] * evalPhase(p, mu);
    }
  }
  return 2 * std::numbers::pi * sum;
}

TEST(Phase, SamplingMatchesPdfChiSquare) {
  const int bins = 100;
  const long n = 200000;
  for (const PhaseFunction& p : allCases()) {
    if (std::abs(p.g) > 0.99) continue;  // peak narrower than a bin: see ExtremeAnisotropy
    std::vector<double> expected(bins);
    for (int b = 0; b < bins; ++b) {
      const double t0 = double(b) / bins, t1 = double(b + 1) / bins;
      expected[b] = n * binProbability(p, 1 - 2 * t1 * t1, 1 - 2 * t0 * t0);  // mu = 1 - 2t^2
    }
    std::vector<long> count(bins, 0);
    Rng rng(12345, 0);
    for (long i = 0; i < n; ++i) {
      const double mu = samplePhaseCos(p, rng.uniform(), rng.uniform());
      ASSERT_TRUE(mu >= -1 && mu <= 1) << label(p);
      const double t = std::sqrt(std::max(0.0, (1 - mu) / 2));
      count[std::min(bins - 1, int(t * bins))]++;
    }
    double chi2 = 0, e_acc = 0, o_acc = 0, total_e = 0;
    int cells = 0;
    for (int b = 0; b < bins; ++b) {
      e_acc += expected[b];
      o_acc += double(count[b]);
      total_e += expected[b];
      if (e_acc >= 5 || b == bins - 1) {
        chi2 += (o_acc - e_acc) * (o_acc - e_acc) / e_acc;
        ++cells;
        e_acc = o_acc = 0;
      }
    }
    EXPECT_NEAR(total_e / n, 1.0, 1e-6) << label(p);
    const double k = cells - 1;
    const double c = 1 - 2 / (9 * k) + 3.0902 * std::sqrt(2 / (9 * k));
    const double critical = k * c * c * c;
    EXPECT_LT(chi2, critical) << label(p);
    std::printf("chi2 %-44s %7.1f  dof %3.0f  critical(0.999) %.1f\n", label(p).c_str(), chi2, k,
                critical);
  }
}

// |g| = 0.9999: the sampler is the exact inverse CDF, so F(sample(u)) = u. Checked in the HG
// cumulative variable where the CDF is known in closed form for HG, and for the Draine family
// via the mean cosine: E[mu] for Cornette-Shanks is 3g(4 + g^2)/(5(2 + g^2)).
TEST(Phase, ExtremeAnisotropySampling) {
  for (double g : {0.9999, -0.9999}) {
    const PhaseFunction hg = make(Kind::HenyeyGreenstein, g);
    for (double u : {1e-9, 1e-4, 0.1, 0.5, 0.9, 0.9999, 1 - 1e-9}) {
      const double mu = samplePhaseCos(hg, u, 0.5);
      // HG CDF from mu = -1: F = (1 - g^2)/(2g) (1/s - 1/(1 + g)), s = sqrt(1 + g^2 - 2 g mu).
      // (1 + g^2 - 2 g mu written without cancellation at either peak.)
      const double s = std::sqrt(g > 0 ? (1 - g) * (1 - g) + 2 * g * (1 - mu)
                                       : (1 + g) * (1 + g) - 2 * g * (1 + mu));
      const double F = (1 - g * g) / (2 * g) * (1 / s - 1 / (1 + g));
      EXPECT_NEAR(F, u, 1e-9 + 1e-7 * u) << "g=" << g << " u=" << u;
    }
  }
  for (double g : {0.9999, 0.9, -0.9999}) {
    const PhaseFunction cs = make(Kind::CornetteShanks, g);
    Rng rng(777, 3);
    const long n = 400000;
    double sum = 0, sum2 = 0;
    for (long i = 0; i < n; ++i) {
      const double mu = samplePhaseCos(cs, rng.uniform(), rng.uniform());
      sum += mu;
      sum2 += mu * mu;
    }
    const double mean = sum / n;
    const double se = std::sqrt((sum2 / n - mean * mean) / n);
    const double exact = 3 * g * (4 + g * g) / (5 * (2 + g * g));
    EXPECT_NEAR(mean, exact, 4 * se + 1e-12) << "g=" << g;
  }
}

TEST(Phase, JendersieDeonFitsAreInRange) {
  for (double d : {0.1, 0.5, 1.0, 1.5, 3.0, 5.0, 10.0, 20.0, 50.0}) {
    const JendersieDeonFit f = jendersieDeonFit(d);
    EXPECT_GT(f.g_hg, -1);
    EXPECT_LT(f.g_hg, 1);
    EXPECT_GT(f.g_d, -1);
    EXPECT_LT(f.g_d, 1);
    EXPECT_GT(f.alpha, 0);
    EXPECT_GT(f.w_d, 0);
    EXPECT_LT(f.w_d, 1);
  }
  // At d = 10 um (eqs. 7-10): g_HG = exp(-0.0990567/8.32846) = 0.988176.
  EXPECT_NEAR(jendersieDeonFit(10).g_hg, std::exp(-0.0990567 / (10 - 1.67154)), 1e-15);
}

TEST(Phase, ValidationNamesFieldAndRange) {
  auto message = [](const PhaseFunction& p) {
    try {
      validatePhase(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(make(Kind::HenyeyGreenstein, 1.0)).find("g must be in (-1, 1)"),
            std::string::npos);
  EXPECT_NE(message(make(Kind::CornetteShanks, -1.5)).find("g must be in (-1, 1)"),
            std::string::npos);
  EXPECT_NE(message(make(Kind::CornetteShanks, std::nan(""))).find("g must be"), std::string::npos);
  EXPECT_NE(message(make(Kind::TwoLobeHG, 0.5, 1.2, 0.5)).find("g_back must be in (-1, 1)"),
            std::string::npos);
  EXPECT_NE(message(make(Kind::TwoLobeHG, 0.5, 0.2, 1.5)).find("weight must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message(make(Kind::JendersieDeon, 0, 0, 1, 60)).find("diameter_um must be in"),
            std::string::npos);
  EXPECT_NO_THROW(validatePhase(make(Kind::HenyeyGreenstein, 0.9999)));
  EXPECT_NO_THROW(validatePhase(make(Kind::JendersieDeon, 0, 0, 1, 10)));
}

}  // namespace
}  // namespace sky::ref
