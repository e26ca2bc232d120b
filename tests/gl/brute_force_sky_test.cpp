// brute_force_sky against closed forms. Looking at the zenith with the sun at the zenith, light
// scattered at altitude h came down from the top to h and goes on down to the camera, so every
// scattering point sees the same total transmittance exp(-tau(h0, top)) and
//   L = E exp(-tau) sum_i p_i(nu = 1) sigma_s,i int_h0^top rho_i(h) dh
// exactly (single scattering, point sun). Both integrals have closed forms for the exponential
// and the piecewise-linear (ozone tent) profiles.
#include <cmath>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "reference/atmosphere.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class BruteForceSkyTest : public GlTest {};

// int_a^b rho(h) dh for one profile, closed form.
double densityIntegral(const ref::DensityProfile& p, double a, double b) {
  using K = ref::DensityProfile::Kind;
  if (p.kind == K::Constant) return b - a;
  if (p.kind == K::Exponential) {
    const double H = p.scale_height_m;
    return H * (std::exp(-a / H) - std::exp(-b / H));
  }
  EXPECT_EQ(p.kind, K::Layers);
  double sum = 0;  // exact trapezoids of the piecewise-linear profile, clipped to [a, b]
  const auto& x = p.layer_altitude_m;
  const auto& y = p.layer_density;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    const double lo = std::max(a, x[i]), hi = std::min(b, x[i + 1]);
    if (hi <= lo) continue;
    auto at = [&](double h) { return y[i] + (y[i + 1] - y[i]) * (h - x[i]) / (x[i + 1] - x[i]); };
    sum += 0.5 * (at(lo) + at(hi)) * (hi - lo);
  }
  return sum;
}

std::vector<double> zenithClosedForm(const ref::Atmosphere& atm, double h0) {
  const double top = atm.top_radius_m - atm.bottom_radius_m;
  std::vector<double> L(3);
  for (size_t c = 0; c < 3; ++c) {
    double tau = 0, scatter = 0;
    for (const ref::Component& comp : atm.components) {
      const double I = densityIntegral(comp.density, h0, top);
      tau += (comp.sigma_s[c] + comp.sigma_a[c]) * I;
      scatter += ref::evalPhase(comp.phase, 1.0) * comp.sigma_s[c] * I;
    }
    L[c] = atm.solar_irradiance[c] * std::exp(-tau) * scatter;
  }
  return L;
}

// Radiance of the centre pixel of a 5x5 image looking straight up, sun at the zenith.
std::vector<double> renderZenith(int primary_steps, double h0) {
  Scene s;
  s.sky.method = SkyMethod::BruteForce;
  s.width = s.height = 5;
  s.camera.pitch_deg = 90;
  s.camera.altitude_m = h0;
  s.sun.zenith_deg = 0;
  s.sky_march.primary_steps = primary_steps;
  s.sky_march.light_steps = std::min(primary_steps, 256);  // both quadratures refine together
  Renderer r(glContext());
  r.setScene(s);
  r.renderFrame();
  const Image img = r.readRadiance();
  return {img.at(2, 2, 0), img.at(2, 2, 1), img.at(2, 2, 2)};
}

double maxRelError(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0;
  for (size_t c = 0; c < a.size(); ++c) e = std::max(e, std::abs(a[c] - b[c]) / std::abs(b[c]));
  return e;
}

TEST_F(BruteForceSkyTest, ZenithMatchesClosedFormAndConvergesAtSecondOrder) {
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  for (double h0 : {0.0, 1000.0, 20000.0}) {
    const std::vector<double> exact = zenithClosedForm(atm, h0);
    const double e32 = maxRelError(renderZenith(32, h0), exact);
    const double e128 = maxRelError(renderZenith(128, h0), exact);
    const double e240 = maxRelError(renderZenith(240, h0), exact);
    std::printf("h0 = %6.0f m: max rel error 32 steps %.2e, 128 steps %.2e, 240 steps %.2e\n", h0, e32, e128, e240);
    EXPECT_LT(e240, 1e-4) << "h0 " << h0;
    // Midpoint-type rule: error ~ N^-2, so 4x the steps cuts it ~16x; float round-off bounds
    // the ratio once the error nears 1e-6.
    if (e128 > 1e-5) {
      EXPECT_GT(e32 / e128, 8.0) << "h0 " << h0;
    }
  }
}

TEST_F(BruteForceSkyTest, ImageIsFiniteNonNegativeAndBrightestTowardsTheSun) {
  Scene s;
  s.sky.method = SkyMethod::BruteForce;
  s.width = 64;
  s.height = 32;
  s.camera.projection = Projection::Equirect;
  s.sun.zenith_deg = 60;
  s.sun.azimuth_deg = 25;
  Renderer r(glContext());
  r.setScene(s);
  r.renderFrame();
  const Image img = r.readRadiance();
  for (float v : img.pixels) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.0f);
  }
  // Row at zenith angle 60 deg (the sun's): column 0 looks at the sun's azimuth, where the Mie
  // forward peak makes the sky brightest; the middle column looks away from it.
  const int row = static_cast<int>(60.0 / 180.0 * s.height);
  EXPECT_GT(img.at(0, row, 1), 3.0f * img.at(s.width / 2, row, 1));
  // Blue sky: at the zenith the 440 nm channel exceeds the 680 nm channel.
  EXPECT_GT(img.at(s.width / 4, 0, 2), img.at(s.width / 4, 0, 0));
}

TEST_F(BruteForceSkyTest, SunBelowTheHorizonAndCameraInOrbitStayFinite) {
  for (double sun : {95.0, 108.0, 180.0}) {
    for (double alt : {0.0, 100e3, 36000e3}) {
      Scene s;
      s.sky.method = SkyMethod::BruteForce;
  s.sky.method = SkyMethod::BruteForce;
      s.width = 32;
      s.height = 16;
      s.camera.projection = Projection::Equirect;
      s.camera.altitude_m = alt;
      s.sun.zenith_deg = sun;
      Renderer r(glContext());
      r.setScene(s);
      r.renderFrame();
      for (float v : r.readRadiance().pixels) {
        ASSERT_TRUE(std::isfinite(v)) << "sun " << sun << " alt " << alt;
        ASSERT_GE(v, 0.0f);
      }
    }
  }
}

TEST_F(BruteForceSkyTest, MarchBeyondTheDriversLoopLimitIsRefusedNotWrong) {
  Scene s;
  s.sky.method = SkyMethod::BruteForce;
  s.sky_march.primary_steps = 512;
  s.sky_march.light_steps = 256;
  Renderer r(glContext());
  if (glContext().info().renderer.find("llvmpipe") == std::string::npos) {
    EXPECT_NO_THROW(r.setScene(s));  // drivers without the cap run it
    return;
  }
  try {
    r.setScene(s);
    FAIL() << "expected the plan to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("65535"), std::string::npos) << e.what();
  }
}

TEST_F(BruteForceSkyTest, PlanHoldsOnlyWhatTheOutputNeeds) {
  Scene s;
  s.sky.method = SkyMethod::BruteForce;
  Renderer r(glContext());
  r.setScene(s, OutputRequest{false});
  EXPECT_TRUE(r.plan().has("brute_force_sky"));
  EXPECT_FALSE(r.plan().has("tonemap"));
  s.width = 16;
  s.height = 8;
  r.setScene(s, OutputRequest{false});
  r.renderFrame();
  EXPECT_EQ(sky::testing::allocatedTextures(r), std::vector<std::string>{"radiance"});
}

}  // namespace
}  // namespace sky::test
