// The cloud image estimators (cloud_image.h) against closed forms and the slab path tracer, on a
// homogeneous layer (CloudFieldOptions::homogeneous_density) under a vacuum atmosphere
// (T_atm = 1, E_sun = 1) around a planet of radius 1e9 m, where curvature is negligible: over
// the few km a path wanders the shell sags by x^2 / (2 R) < 0.02 m.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reference/cloud_image.h"
#include "reference/cloud_image_file.h"
#include "reference/slab_path_tracer.h"

namespace sky::ref {
namespace {

Atmosphere vacuum() {
  Atmosphere a;
  a.name = "vacuum";
  a.wavelengths_nm = {550};
  a.bottom_radius_m = 1e9;
  a.top_radius_m = 1e9 + 1e5;
  a.solar_irradiance = {1.0};
  a.ground_albedo = {0.0};
  return a;
}

// A slab bottom..top with sigma_t = extinction (density 1 everywhere in the shell).
CloudField homogeneousSlab(double bottom, double top, double extinction, double albedo) {
  CloudParams p;
  p.planet_radius_m = 1e9;
  p.bottom_m = bottom;
  p.top_m = top;
  p.extinction_per_m = extinction;
  p.albedo = albedo;
  p.ambient = false;
  CloudFieldOptions o;
  o.homogeneous_density = 1;
  return CloudField(p, o);
}

CloudCamera onePixel(double altitude, double pitch) {
  CloudCamera c;
  c.altitude_m = altitude;
  c.pitch_deg = pitch;
  c.width = c.height = 1;
  return c;
}

TEST(CloudImage, PixelDirectionsFollowTheGpuCamera) {
  CloudCamera cam;
  cam.width = 3;
  cam.height = 3;
  cam.heading_deg = 30;
  cam.pitch_deg = 20;
  cam.fov_deg = 60;
  const CloudSun sun{60, 10};
  const double h = 30 * std::numbers::pi / 180, pch = 20 * std::numbers::pi / 180;
  const Vec3 forward{std::cos(pch) * std::cos(h), std::cos(pch) * std::sin(h), std::sin(pch)};
  const Vec3 centre = cloudPixelDirection(cam, sun, 1, 1);
  EXPECT_NEAR(centre.x, forward.x, 1e-15);
  EXPECT_NEAR(centre.y, forward.y, 1e-15);
  EXPECT_NEAR(centre.z, forward.z, 1e-15);
  // Row 0 is the top: its ray is higher; column 2 is to the right (right = (sin h, -cos h, 0)).
  EXPECT_GT(cloudPixelDirection(cam, sun, 1, 0).z, centre.z);
  const Vec3 r = cloudPixelDirection(cam, sun, 2, 1);
  EXPECT_GT(r.x * std::sin(h) - r.y * std::cos(h), 0.0);
  // Pixel (2, 1) is 2/3 of tan(fov/2) to the right: the angle to forward is atan(2/3 tan 30).
  const double cosang = r.x * forward.x + r.y * forward.y + r.z * forward.z;
  EXPECT_NEAR(std::acos(cosang), std::atan(2.0 / 3.0 * std::tan(std::numbers::pi / 6)), 1e-12);
  // Equirect: column i at azimuth sun + 2 pi (i + 0.5) / W, row j at zenith pi (j + 0.5) / H.
  cam.projection = Projection::Equirect;
  cam.width = 8;
  cam.height = 4;
  const Vec3 e = cloudPixelDirection(cam, sun, 1, 0);
  const double az = 10 * std::numbers::pi / 180 + 2 * std::numbers::pi * 1.5 / 8, zen = std::numbers::pi / 8;
  EXPECT_NEAR(e.x, std::sin(zen) * std::cos(az), 1e-15);
  EXPECT_NEAR(e.y, std::sin(zen) * std::sin(az), 1e-15);
  EXPECT_NEAR(e.z, std::cos(zen), 1e-15);
}

// Single scattering of a homogeneous slab (thickness D, tau = sigma D) seen from below at the
// zenith (mu_v = 1), sun at mu_s: a point at depth z above the base sees the camera through
// e^-sigma z and the sun through e^-sigma (D - z) / mu_s, so
//   L = int_0^D sigma_s p(mu_s) E e^-sigma z e^-sigma (D - z) / mu_s dz
//     = omega p(mu_s) E mu_s (e^-tau - e^-tau/mu_s) / (1 - mu_s)           (mu_s != 1),
// with cos theta = dot(view, sun) = mu_s; and T_c = e^-tau.
TEST(CloudImage, SingleScatteringOfAHomogeneousSlabMatchesTheClosedForm) {
  const double tau = 1, omega = 0.9, mu_s = 0.5;
  const CloudField slab = homogeneousSlab(1000, 1100, tau / 100, omega);
  CloudImageOptions opt;
  opt.threads = 2;
  const CloudImage img = renderCloudImage(vacuum(), slab, onePixel(0, 90), {60, 0}, opt);
  const double p = evalPhase(cloudPhaseFunction(slab.params()), mu_s);
  const double expected = omega * p * mu_s * (std::exp(-tau) - std::exp(-tau / mu_s)) / (1 - mu_s);
  EXPECT_NEAR(img.transmittance[0], std::exp(-tau), 1e-12);
  const double L = img.radiance[0], est = img.radiance_se[0];
  std::printf("single slab: L %.8g expected %.8g rel error %.2e, step-halving estimate %.2e\n", L, expected,
              (L - expected) / expected, est / expected);
  EXPECT_NEAR(L, expected, 5e-3 * expected);  // 10 nodes over the slab at the default step
  // The error estimate of the second-order rule is honest: the actual error is within 2x of it.
  EXPECT_LE(std::abs(L - expected), 2 * est + 1e-7 * expected);
  EXPECT_LT(est, 5e-3 * expected);
  // Refining the steps converges to the closed form.
  opt.step_m = 0.5;
  opt.sun_step_m = 0.5;
  const CloudImage fine = renderCloudImage(vacuum(), slab, onePixel(0, 90), {60, 0}, opt);
  std::printf("single slab, 0.5 m steps: rel error %.2e, estimate %.2e\n", (fine.radiance[0] - expected) / expected,
              fine.radiance_se[0] / expected);
  EXPECT_NEAR(fine.radiance[0], expected, 1e-5 * expected);
  // Seen from above at the nadir (reflection): depth z below the top sees the camera through
  // e^-sigma z and the sun through e^-sigma z / mu_s, cos theta = dot(down, sun) = -mu_s:
  //   L = omega p(-mu_s) E (1 - e^-tau (1 + 1/mu_s)) / (1 + 1/mu_s).
  const CloudImage above = renderCloudImage(vacuum(), slab, onePixel(3000, -90), {60, 0}, opt);
  const double p_back = evalPhase(cloudPhaseFunction(slab.params()), -mu_s);
  const double expected_r = omega * p_back * (1 - std::exp(-tau * (1 + 1 / mu_s))) / (1 + 1 / mu_s);
  std::printf("single slab from above: L %.8g expected %.8g rel error %.2e, estimate %.2e\n", above.radiance[0],
              expected_r, (above.radiance[0] - expected_r) / expected_r, above.radiance_se[0] / expected_r);
  EXPECT_NEAR(above.radiance[0], expected_r, 1e-5 * expected_r);
  EXPECT_EQ(img.stats.violations, 0);
}

// All orders, conservative and not: the radiance leaving a slab of tau = 2 along the normal,
// against the slab path tracer's intensities (slab_path_tracer.h, I(mu) / (mu0 F), black
// boundaries; the cloud renderer's L_c = I(mu = 1) / (mu0 F) mu0 E_sun):
//   camera below looking up: diffuse transmission; camera above looking down: reflection.
struct SlabCase {
  double albedo;
};
class CloudImageFullVsSlab : public ::testing::TestWithParam<SlabCase> {};

TEST_P(CloudImageFullVsSlab, NormalRadianceMatchesTheSlabPathTracer) {
  const double tau = 2, mu0 = 0.5;
  const double omega = GetParam().albedo;
  const CloudField slab = homogeneousSlab(1000, 1200, tau / 200, omega);
  SlabProblem prob;
  prob.tau = tau;
  prob.albedo = omega;
  prob.phase = cloudPhaseFunction(slab.params());
  prob.mu0 = mu0;
  prob.mu_out = {1.0};
  SlabOptions so;
  so.samples = 400000;
  so.seed = 3;
  so.threads = 2;
  const SlabEstimate ref = pathTraceSlab(prob, so);
  CloudImageOptions opt;
  opt.mode = CloudImageMode::Full;
  opt.spp = 160000;
  opt.threads = 2;
  const CloudImage below = renderCloudImage(vacuum(), slab, onePixel(0, 90), {60, 0}, opt);
  const CloudImage above = renderCloudImage(vacuum(), slab, onePixel(3000, -90), {60, 0}, opt);
  const double t_ref = ref.transmitted_intensity[0] * mu0, t_se = ref.transmitted_intensity_se[0] * mu0;
  const double r_ref = ref.reflected_intensity[0] * mu0, r_se = ref.reflected_intensity_se[0] * mu0;
  std::printf("albedo %g: T(mu=1) %.6g +- %.2g vs slab %.6g +- %.2g; R(mu=1) %.6g +- %.2g vs slab %.6g +- %.2g\n",
              omega, below.radiance[0], below.radiance_se[0], t_ref, t_se, above.radiance[0], above.radiance_se[0],
              r_ref, r_se);
  EXPECT_NEAR(below.radiance[0], t_ref, 3.5 * std::hypot(below.radiance_se[0], t_se));
  EXPECT_NEAR(above.radiance[0], r_ref, 3.5 * std::hypot(above.radiance_se[0], r_se));
  EXPECT_LT(below.radiance_se[0], 0.01 * t_ref);  // the comparison has power
  EXPECT_LT(above.radiance_se[0], 0.01 * r_ref);
  EXPECT_NEAR(below.transmittance[0], std::exp(-tau), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(CloudAlbedo, CloudImageFullVsSlab, ::testing::Values(SlabCase{1.0}, SlabCase{0.9}));

// The ambient path: a conservative thin slab (tau = 0.05) lit only by an isotropic sky of
// radiance L = 1 from the upper hemisphere (no sun, nothing from below), seen from below at the
// zenith. Energy bounds the answer: L_c + T_c L <= L (a conservative slab cannot brighten an
// isotropic sky, and the lower hemisphere is dark); and at least the forward-scattered share of
// the first order arrives: with the two-lobe HG (0.8 / -0.3, w = 0.7) far more than 30% of the
// scattered light goes into the lower hemisphere, so L_c + T_c L >= e^-tau + 0.3 (1 - e^-tau).
// A path that never collected the ambient (L_c = 0) or collected it twice (> 1) fails.
TEST(CloudImage, FullModeAmbientConservesAnIsotropicSky) {
  const double tau = 0.05;
  const CloudField thin = [&] {
    CloudParams p;
    p.planet_radius_m = 1e9;
    p.bottom_m = 1000;
    p.top_m = 1100;
    p.extinction_per_m = tau / 100;
    p.albedo = 1;
    p.ambient = true;
    CloudFieldOptions o;
    o.homogeneous_density = 1;
    return CloudField(p, o);
  }();
  Atmosphere atm = vacuum();
  atm.solar_irradiance = {0.0};
  CloudImageOptions opt;
  opt.mode = CloudImageMode::Full;
  opt.spp = 20000;
  opt.threads = 2;
  opt.ambient_radiance = Spectrum{1.0};
  const CloudImage img = renderCloudImage(atm, thin, onePixel(0, 90), {60, 0}, opt);
  const double total = img.radiance[0] + img.transmittance[0] * 1.0;
  std::printf("ambient: L_c %.6g +- %.2g, T_c %.6g, L_c + T_c L_amb = %.6g (upper-hemisphere sky: < 1)\n",
              img.radiance[0], img.radiance_se[0], img.transmittance[0], total);
  // Light scattered down into the base comes from the upper hemisphere only, and the part of
  // the single scattering fed by the lower hemisphere is missing (no light from below): so the
  // sum lies below 1, by at most the downward-scattered half of the first order.
  EXPECT_LE(total, 1 + 3 * img.radiance_se[0]);
  EXPECT_GE(total, std::exp(-tau) + 0.3 * (1 - std::exp(-tau)));
  EXPECT_GT(img.radiance[0], 0);
}

TEST(CloudImage, UnderestimatedMajorantThrows) {
  CloudParams p;
  p.planet_radius_m = 1e9;
  p.ambient = false;
  CloudFieldOptions o;
  o.homogeneous_density = 0.5;
  o.majorant_scale = 0.9;
  const CloudField f(p, o);
  for (CloudImageMode mode : {CloudImageMode::Single, CloudImageMode::Full}) {
    CloudImageOptions opt;
    opt.mode = mode;
    opt.spp = 4;
    try {
      renderCloudImage(vacuum(), f, onePixel(0, 90), {60, 0}, opt);
      FAIL() << "a majorant scaled by 0.9 went unnoticed";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("majorant violated"), std::string::npos) << e.what();
    }
  }
}

TEST(CloudImage, DeterministicPerSeedWhateverTheThreads) {
  const CloudField slab = homogeneousSlab(1000, 1300, 0.01, 0.95);
  CloudCamera cam;
  cam.width = 4;
  cam.height = 3;
  cam.pitch_deg = 60;
  CloudImageOptions opt;
  opt.mode = CloudImageMode::Full;
  opt.spp = 16;
  opt.threads = 1;
  const CloudImage a = renderCloudImage(vacuum(), slab, cam, {40, 0}, opt);
  opt.threads = 3;
  const CloudImage b = renderCloudImage(vacuum(), slab, cam, {40, 0}, opt);
  EXPECT_EQ(a.radiance, b.radiance);
  EXPECT_EQ(a.radiance_se, b.radiance_se);
  opt.seed = 2;
  const CloudImage c = renderCloudImage(vacuum(), slab, cam, {40, 0}, opt);
  EXPECT_NE(a.radiance, c.radiance);
}

TEST(CloudImage, BadOptionsNameTheField) {
  const CloudField slab = homogeneousSlab(1000, 1100, 0.01, 0.9);
  CloudImageOptions opt;
  opt.spp = 1;
  try {
    renderCloudImage(vacuum(), slab, onePixel(0, 90), {60, 0}, opt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spp must be in [2"), std::string::npos) << e.what();
  }
  opt = {};
  CloudCamera cam = onePixel(0, 90);
  cam.width = 0;
  EXPECT_THROW(renderCloudImage(vacuum(), slab, cam, {60, 0}, opt), std::invalid_argument);
  Atmosphere earthish = vacuum();
  earthish.bottom_radius_m = 6360e3;  // the field was made for R = 1e9
  EXPECT_THROW(renderCloudImage(earthish, slab, onePixel(0, 90), {60, 0}, opt), std::invalid_argument);
}

TEST(CloudImage, ExrRoundTripKeepsChannelsAndRowOrder) {
  CloudImage img;
  img.width = 3;
  img.height = 2;
  img.wavelengths_nm = {680, 550, 440};
  for (int p = 0; p < 6; ++p) {
    for (int w = 0; w < 3; ++w) {
      img.radiance.push_back(0.1 * p + 0.01 * w);
      img.radiance_se.push_back(1e-4 * (p + 1) + 1e-5 * w);
    }
    img.transmittance.push_back(p / 6.0);
  }
  const std::string path = (std::filesystem::temp_directory_path() / "cloud_image_roundtrip_test.exr").string();
  writeCloudImageExr(path, img);
  const CloudImage back = readCloudImageExr(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.width, 3);
  ASSERT_EQ(back.height, 2);
  for (size_t k = 0; k < img.radiance.size(); ++k) {
    EXPECT_NEAR(back.radiance[k], img.radiance[k], 1e-7 * (1 + img.radiance[k]));
    EXPECT_NEAR(back.radiance_se[k], img.radiance_se[k], 1e-9);
  }
  for (size_t k = 0; k < img.transmittance.size(); ++k) EXPECT_NEAR(back.transmittance[k], img.transmittance[k], 1e-7);
}

}  // namespace
}  // namespace sky::ref
