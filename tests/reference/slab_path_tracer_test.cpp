// Slab path tracer against closed forms and published tables.
#include "reference/slab_path_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "reference/chandrasekhar_h.h"
#include "reference/gauss_legendre.h"

namespace sky::ref {
namespace {

using Kind = PhaseFunction::Kind;

PhaseFunction phaseOf(Kind k, double g = 0) {
  PhaseFunction p;
  p.kind = k;
  p.g = g;
  return p;
}

SlabEstimate run(double tau, double albedo, PhaseFunction phase, double mu0, long samples,
                 std::vector<double> mu_out = {}, int max_orders = -1, std::uint64_t seed = 7) {
  SlabProblem p;
  p.tau = tau;
  p.albedo = albedo;
  p.phase = phase;
  p.mu0 = mu0;
  p.mu_out = std::move(mu_out);
  SlabOptions o;
  o.samples = samples;
  o.seed = seed;
  o.max_orders = max_orders;
  o.threads = 2;
  return pathTraceSlab(p, o);
}

// |value - expected| within max(3 sigma, rel * expected).
void expectAgree(const char* what, double value, double se, double expected, double rel) {
  const double tol = std::max(3 * se, rel * std::abs(expected));
  EXPECT_NEAR(value, expected, tol) << what << ": " << value << " +- " << se;
  std::printf("%-44s %.6f +- %.6f  expected %.6f  (%+.2f sigma)\n", what, value, se, expected,
              se > 0 ? (value - expected) / se : 0.0);
}

TEST(SlabPathTracer, DirectTransmittanceIsBeerLambert) {
  for (double mu0 : {1.0, 0.4}) {
    const SlabEstimate e = run(0.7, 0.5, phaseOf(Kind::Uniform), mu0, 200000);
    expectAgree("T0 = exp(-tau/mu0)", e.direct_transmittance, e.direct_transmittance_se,
                std::exp(-0.7 / mu0), 0.0);
  }
}

// Order-1 (single-scattering) intensities of a slab, isotropic phase, per unit incident flux:
//   I_up(mu)/(mu0 F) = omega p / (mu0 + mu) (1 - exp(-tau (1/mu0 + 1/mu))),  p = 1/(4 pi),
//   I_dn(mu)/(mu0 F) = omega p / (mu0 - mu) (exp(-tau/mu0) - exp(-tau/mu))   (mu != mu0),
// from integrating F e^{-t/mu0} omega sigma p e^{-(...)/mu} / mu over depth. Fluxes follow by
// R1 = 2 pi integral_0^1 I_up mu dmu (Gauss-Legendre, 64 nodes: the integrand is smooth).
TEST(SlabPathTracer, SingleScatteringMatchesClosedForm) {
  const double tau = 0.1, omega = 0.8, mu0 = 0.6, p = 0.25 * std::numbers::inv_pi;
  const std::vector<double> mus{0.2, 0.5, 1.0};
  const SlabEstimate e = run(tau, omega, phaseOf(Kind::Uniform), mu0, 400000, mus, 1);
  auto up = [&](double mu) {
    return omega * p / (mu0 + mu) * (1 - std::exp(-tau * (1 / mu0 + 1 / mu)));
  };
  auto down = [&](double mu) {
    return omega * p / (mu0 - mu) * (std::exp(-tau / mu0) - std::exp(-tau / mu));
  };
  for (size_t k = 0; k < mus.size(); ++k) {
    expectAgree("order-1 I_up/(mu0 F)", e.reflected_intensity[k], e.reflected_intensity_se[k],
                up(mus[k]), 0.0);
    expectAgree("order-1 I_dn/(mu0 F)", e.transmitted_intensity[k],
                e.transmitted_intensity_se[k], down(mus[k]), 0.0);
  }
  const GaussLegendreRule rule = gaussLegendre(64);
  double r1 = 0, t1 = 0;
  for (size_t i = 0; i < rule.x.size(); ++i) {
    const double mu = 0.5 * (rule.x[i] + 1), w = 0.5 * rule.w[i];
    r1 += 2 * std::numbers::pi * w * mu * up(mu);
    t1 += 2 * std::numbers::pi * w * mu * down(mu);
  }
  expectAgree("order-1 R", e.reflectance, e.reflectance_se, r1, 0.0);
  expectAgree("order-1 Td", e.diffuse_transmittance, e.diffuse_transmittance_se, t1, 0.0);
}

TEST(SlabPathTracer, ConservativeSlabConservesEnergy) {
  for (Kind k : {Kind::Uniform, Kind::HenyeyGreenstein, Kind::CornetteShanks}) {
    const SlabEstimate e = run(3.0, 1.0, phaseOf(k, 0.6), 0.5, 100000);
    const double sum = e.reflectance + e.diffuse_transmittance + e.direct_transmittance;
    // Each path leaves with weight 1 through one face (omega = 1: no absorption, and roulette
    // never fires at weight 1), so the sum is 1 to rounding unless paths are lost.
    EXPECT_NEAR(sum, 1.0, 1e-12) << phaseName(k);
  }
}

TEST(SlabPathTracer, InfiniteMediumFurnaceAndEventCount) {
  SlabOptions o;
  o.samples = 100000;
  o.threads = 2;
  for (double omega : {0.5, 0.9, 0.99}) {
    const InfiniteMediumEstimate e =
        pathTraceInfiniteMedium(omega, phaseOf(Kind::HenyeyGreenstein, 0.7), o);
    expectAgree("furnace L / (eps / sigma_a)", e.radiance_ratio, e.radiance_ratio_se, 1.0, 0.0);
    expectAgree("mean scatterings = w / (1 - w)", e.mean_scatterings, e.mean_scatterings_se,
                omega / (1 - omega), 0.0);
  }
}

// Chandrasekhar: H(1) = 2.9078 for conservative isotropic scattering (Chandrasekhar 1950,
// Table XI), H(0) = 1, and the exact moments integral_0^1 H dmu = (2/omega)(1 - sqrt(1 - omega))
// and, at omega = 1, integral_0^1 H mu dmu = 2/sqrt(3).
TEST(Chandrasekhar, HFunctionValuesAndMoments) {
  const ChandrasekharH h1(1.0);
  EXPECT_NEAR(h1(1.0), 2.9078, 5e-5);
  EXPECT_NEAR(h1(0.0), 1.0, 1e-12);
  // H has a mu ln(mu) term at 0, so the moments are integrated on geometric panels
  // [0, 1e-8], [1e-8, 1e-7], ..., [0.1, 1] with 20 Gauss-Legendre nodes each.
  const GaussLegendreRule rule = gaussLegendre(20);
  for (double omega : {1.0, 0.9, 0.5}) {
    const ChandrasekharH h(omega);
    double m0 = 0, m1 = 0, lo = 0;
    for (int p = -8; p <= 0; ++p) {
      const double hi = std::pow(10.0, p);
      for (size_t i = 0; i < rule.x.size(); ++i) {
        const double mu = lo + (hi - lo) * 0.5 * (rule.x[i] + 1), w = (hi - lo) * 0.5 * rule.w[i];
        m0 += w * h(mu);
        m1 += w * h(mu) * mu;
      }
      lo = hi;
    }
    EXPECT_NEAR(m0, 2 / omega * (1 - std::sqrt(1 - omega)), 1e-9) << omega;
    if (omega == 1.0) {
      EXPECT_NEAR(m1, 2 / std::sqrt(3.0), 1e-9);
    }
  }
}

// Semi-infinite isotropic medium: plane albedo A(mu0) = 1 - H(mu0) sqrt(1 - omega).
TEST(Chandrasekhar, SemiInfinitePlaneAlbedo) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double omega : {0.5, 0.9}) {
    const ChandrasekharH h(omega);
    for (double mu0 : {1.0, 0.3}) {
      const SlabEstimate e = run(inf, omega, phaseOf(Kind::Uniform), mu0, 200000);
      expectAgree("semi-infinite A(mu0) vs 1 - H sqrt(1-w)", e.reflectance, e.reflectance_se,
                  h.planeAlbedo(mu0), 0.0);
    }
  }
}

// Published slab fluxes, as the DISORT test suite (disotest, cases 1-3) lists them, converted to
// fractions of the incident flux mu0 F (DISORT's fluxes divided by mu0 * fbeam). Agreement
// within max(3 sigma, 0.3%): the tables carry 5-6 significant digits.
struct PublishedCase {
  const char* name;
  Kind kind;
  double g, tau, omega, mu0, R, Td, T0;
};

TEST(SlabPathTracer, VanDeHulstTablesAsInDisort) {
  const PublishedCase cases[] = {
      // Test 3a: HG g = 0.75, tau = 1, omega = 1, mu0 = 1 (van de Hulst 1980, Table 37).
      {"HG g=0.75 tau=1 w=1 mu0=1", Kind::HenyeyGreenstein, 0.75, 1.0, 1.0, 1.0, 0.247374 / M_PI,
       1.73849 / M_PI, 1.15573 / M_PI},
      // Test 1b: isotropic, tau = 0.03125, omega = 1, mu0 = 0.1 (van de Hulst, Table 12).
      {"iso tau=0.03125 w=1 mu0=0.1", Kind::Uniform, 0, 0.03125, 1.0, 0.1, 0.422922 / M_PI,
       0.420233 / M_PI, 2.29844 / M_PI},
      // Test 1a: the same with omega = 0.2.
      {"iso tau=0.03125 w=0.2 mu0=0.1", Kind::Uniform, 0, 0.03125, 0.2, 0.1, 0.0799451 / M_PI,
       0.0794108 / M_PI, 2.29844 / M_PI},
      // Test 2b: Rayleigh, tau = 0.2, omega = 1, mu0 = 0.080442 (Sweigart 1970, Table 1).
      {"rayleigh tau=0.2 w=1 mu0=0.080442", Kind::Rayleigh, 0, 0.2, 1.0, 0.080442,
       0.125561 / (M_PI * 0.080442), 0.106123 / (M_PI * 0.080442),
       0.0210311 / (M_PI * 0.080442)},
  };
  for (const PublishedCase& c : cases) {
    const SlabEstimate e = run(c.tau, c.omega, phaseOf(c.kind, c.g), c.mu0, 4000000);
    const std::string n = c.name;
    expectAgree((n + " R").c_str(), e.reflectance, e.reflectance_se, c.R, 0.003);
    expectAgree((n + " Td").c_str(), e.diffuse_transmittance, e.diffuse_transmittance_se, c.Td,
                0.003);
    expectAgree((n + " T0").c_str(), e.direct_transmittance, e.direct_transmittance_se, c.T0,
                0.003);
  }
}

TEST(SlabPathTracer, DeterministicPerSeedAcrossThreadCounts) {
  SlabProblem p;
  p.tau = 2;
  p.albedo = 0.9;
  p.phase = phaseOf(Kind::HenyeyGreenstein, 0.5);
  p.mu0 = 0.7;
  SlabOptions o;
  o.samples = 20000;
  o.seed = 99;
  o.threads = 1;
  const SlabEstimate a = pathTraceSlab(p, o);
  o.threads = 3;
  const SlabEstimate b = pathTraceSlab(p, o);
  EXPECT_EQ(a.reflectance, b.reflectance);
  EXPECT_EQ(a.diffuse_transmittance, b.diffuse_transmittance);
  o.seed = 100;
  const SlabEstimate c = pathTraceSlab(p, o);
  EXPECT_NE(a.reflectance, c.reflectance);
}

TEST(SlabPathTracer, RejectsBadInput) {
  SlabProblem p;
  p.tau = -1;
  EXPECT_THROW(validateSlabProblem(p), std::invalid_argument);
  p.tau = 1;
  p.albedo = 1.5;
  EXPECT_THROW(validateSlabProblem(p), std::invalid_argument);
  p.albedo = 0.5;
  p.mu0 = 0;
  EXPECT_THROW(validateSlabProblem(p), std::invalid_argument);
  p.mu0 = 0.5;
  p.phase = phaseOf(Kind::HenyeyGreenstein, 1.0);
  EXPECT_THROW(validateSlabProblem(p), std::invalid_argument);
}

}  // namespace
}  // namespace sky::ref
