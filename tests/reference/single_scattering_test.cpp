// Single scattering against closed forms in a homogeneous shell.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sky/model/atmosphere_file.h"
#include "reference/single_scattering.h"

namespace sky::ref {
namespace {

Atmosphere homogeneous(double albedo) {
  auto j = nlohmann::json::parse(R"({
      "bottom_radius_m": 6360e3, "top_radius_m": 6370e3, "solar_irradiance": 2.0,
      "components": [ { "sigma_s": 3e-5, "sigma_a": 1e-5, "density": { "type": "constant" },
                        "phase": { "type": "uniform" } } ] })");
  j["ground_albedo"] = albedo;
  return atmosphereFromJson(j, {500});
}

TEST(SingleScattering, ZenithSunZenithViewIsClosedForm) {
  // Sun and view at the zenith: every point t on the ray sees the sun through H - t, the camera
  // through t, so T_view T_sun = exp(-sigma_t H) and L1 = sigma_s p E H exp(-sigma_t H).
  const Atmosphere a = homogeneous(0.0);
  const double H = 10e3, st = 4e-5, ss = 3e-5;
  const OrderOneResult r = singleScattering(a, ViewQuery{0, 0, 0, 0});
  const double want = ss / (4 * std::numbers::pi) * 2.0 * H * std::exp(-st * H);
  EXPECT_NEAR(r.radiance[0], want, 1e-9 * want);
  EXPECT_NEAR(r.transmittance[0], std::exp(-st * H), 1e-12);
}

TEST(SingleScattering, NadirViewFromTheTopSeesTheGroundAndThePath) {
  // From the top looking straight down with the sun at the zenith, a point at depth t below the
  // top sees both the sun and the camera through t: path term
  //   sigma_s p E integral_0^H exp(-2 sigma_t t) dt = sigma_s p E (1 - exp(-2 sigma_t H)) / (2 sigma_t),
  // plus the ground (albedo/pi) E exp(-sigma_t H) (direct irradiance at normal incidence)
  // seen through exp(-sigma_t H).
  const double albedo = 0.3, H = 10e3, st = 4e-5, ss = 3e-5, E = 2.0;
  const Atmosphere a = homogeneous(albedo);
  const OrderOneResult r = singleScattering(a, ViewQuery{H, 0, std::numbers::pi, 0});
  const double path = ss / (4 * std::numbers::pi) * E * (1 - std::exp(-2 * st * H)) / (2 * st);
  const double ground = albedo / std::numbers::pi * E * std::exp(-2 * st * H);
  EXPECT_NEAR(r.radiance[0], path + ground, 1e-9 * (path + ground));
  EXPECT_EQ(r.transmittance[0], 0.0);  // the view ray ends on the ground
}

TEST(SingleScattering, SunFarBelowTheHorizonGivesNoSingleScattering) {
  const Atmosphere a = loadPreset("earth", {550});
  // Sun 30 deg below the horizon: no point of the atmosphere along a zenith view is lit.
  EXPECT_EQ(singleScattering(a, ViewQuery{0, 2.1, 0, 0}).radiance[0], 0.0);
  // A camera in space looking away from the planet sees nothing.
  const OrderOneResult up = singleScattering(a, ViewQuery{1e5, 0.3, 0.2, 0});
  EXPECT_EQ(up.radiance[0], 0.0);
  EXPECT_EQ(up.transmittance[0], 1.0);
}

}  // namespace
}  // namespace sky::ref
