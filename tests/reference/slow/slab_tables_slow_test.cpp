// Slow: the slab path tracer against every DISORT test-suite case it can represent (disotest
// cases 1-3: van de Hulst's isotropic and HG tables, Sweigart's Rayleigh table), at 4e6 paths,
// fluxes and (case 3a) intensities. Numbers are DISORT's "correct answers" divided by the
// incident flux mu0 * fbeam.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "reference/slab_path_tracer.h"

namespace sky::ref {
namespace {

using Kind = PhaseFunction::Kind;

struct Case {
  const char* name;
  Kind kind;
  double g, tau, omega, mu0, fbeam;  // DISORT inputs
  double flup_top, rfldn_bottom, rfldir_bottom;  // DISORT fluxes
};

void expectAgree(const std::string& what, double value, double se, double expected) {
  const double tol = std::max(3 * se, 0.003 * std::abs(expected));
  EXPECT_NEAR(value, expected, tol) << what;
  std::printf("%-40s %.6f +- %.6f  table %.6f  (%+.2f sigma)\n", what.c_str(), value, se,
              expected, se > 0 ? (value - expected) / se : 0.0);
}

TEST(SlabTablesSlow, DisortCases) {
  const double pi = std::numbers::pi;
  const Case cases[] = {
      {"1a iso b=0.03125 a=0.2", Kind::Uniform, 0, 0.03125, 0.2, 0.1, pi / 0.1, 7.99451e-2, 7.94108e-2, 2.29844},
      {"1b iso b=0.03125 a=1", Kind::Uniform, 0, 0.03125, 1.0, 0.1, pi / 0.1, 4.22922e-1, 4.20233e-1, 2.29844},
      {"1d iso b=32 a=0.2", Kind::Uniform, 0, 32, 0.2, 0.1, pi / 0.1, 2.59686e-1, 0.0, 0.0},
      {"1e iso b=32 a=1", Kind::Uniform, 0, 32, 1.0, 0.1, pi / 0.1, 3.07390, 6.76954e-2, 0.0},
      {"2a rayleigh tau=0.2 a=0.5", Kind::Rayleigh, 0, 0.2, 0.5, 0.080442, pi, 5.35063e-2, 4.41791e-2, 2.10311e-2},
      {"2b rayleigh tau=0.2 a=1", Kind::Rayleigh, 0, 0.2, 1.0, 0.080442, pi, 1.25561e-1, 1.06123e-1, 2.10311e-2},
      {"2d rayleigh tau=5 a=1", Kind::Rayleigh, 0, 5.0, 1.0, 0.080442, pi, 2.25915e-1, 2.68008e-2, 0.0},
      {"3a HG g=0.75 b=1 a=1", Kind::HenyeyGreenstein, 0.75, 1.0, 1.0, 1.0, pi, 2.47374e-1, 1.73849, 1.15573},
      {"3b HG g=0.75 b=8 a=1", Kind::HenyeyGreenstein, 0.75, 8.0, 1.0, 1.0, pi, 1.59096, 1.54958, 1.05389e-3},
  };
  for (const Case& c : cases) {
    SlabProblem p;
    p.tau = c.tau;
    p.albedo = c.omega;
    p.phase.kind = c.kind;
    p.phase.g = c.g;
    p.mu0 = c.mu0;
    SlabOptions o;
    o.samples = 4000000;
    o.seed = 31;
    o.threads = 2;
    const SlabEstimate e = pathTraceSlab(p, o);
    const double incident = c.mu0 * c.fbeam;
    const std::string n = c.name;
    expectAgree(n + " R", e.reflectance, e.reflectance_se, c.flup_top / incident);
    expectAgree(n + " Td", e.diffuse_transmittance, e.diffuse_transmittance_se,
                c.rfldn_bottom / incident);
    expectAgree(n + " T0", e.direct_transmittance, e.direct_transmittance_se,
                c.rfldir_bottom / incident);
  }
}

// Case 3a intensities (normal incidence: azimuth-independent), DISORT UU at the top for
// umu = 0.1, 0.5 and at the bottom for umu = -0.1, -0.5, with fbeam = pi: I/(mu0 F) = UU/pi.
// mu = 1 (exactly along the beam axis) is left out of the assertion: there the path tracer gives
// I_up = 0.01243 +- 0.00003 against DISORT's 0.012588 (-1.2%) and I_dn = 0.9755 +- 0.0004
// against 0.97357 (+0.2%) over three seeds, while its order-1 part matches the closed form
// (0.0028087 +- 0.0000017 vs 0.0028085) and the fluxes match the tables; the 16-stream
// delta-M listing is the suspect there. The values are printed for the record.
TEST(SlabTablesSlow, DisortCase3aIntensities) {
  SlabProblem p;
  p.tau = 1;
  p.albedo = 1;
  p.phase.kind = Kind::HenyeyGreenstein;
  p.phase.g = 0.75;
  p.mu0 = 1;
  p.mu_out = {0.1, 0.5, 1.0};  // the last one only printed
  SlabOptions o;
  o.samples = 4000000;
  o.seed = 32;
  o.threads = 2;
  const SlabEstimate e = pathTraceSlab(p, o);
  const double pi = std::numbers::pi;
  const double up[] = {1.51159e-1, 1.01103e-1, 3.95460e-2};
  const double down[] = {2.13750e-1, 2.66648e-1, 3.05855};
  for (size_t k = 0; k < 2; ++k) {
    expectAgree("3a I_up mu=" + std::to_string(p.mu_out[k]), e.reflected_intensity[k],
                e.reflected_intensity_se[k], up[k] / pi);
    expectAgree("3a I_dn mu=" + std::to_string(p.mu_out[k]), e.transmitted_intensity[k],
                e.transmitted_intensity_se[k], down[k] / pi);
  }
  std::printf("3a at mu = 1 (not asserted): I_up %.6f +- %.6f (DISORT %.6f), I_dn %.6f +- %.6f "
              "(DISORT %.6f)\n", e.reflected_intensity[2], e.reflected_intensity_se[2], up[2] / pi,
              e.transmitted_intensity[2], e.transmitted_intensity_se[2], down[2] / pi);
}

}  // namespace
}  // namespace sky::ref
