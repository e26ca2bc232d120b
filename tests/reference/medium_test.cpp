// The reference's evaluation of the model's density profiles (reference/medium.h): the ozone
// tent of the earth preset and a trilinear grid at its texel centres.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reference/atmosphere.h"
#include "reference/medium.h"

namespace sky::ref {
namespace {

TEST(Medium, EarthOzoneTent) {
  const Atmosphere a = loadPreset("earth", {550});
  const Component& o = a.components[2];
  ASSERT_EQ(o.name, "ozone");
  // 0 below 10 km, peak 1 at 25 km, 0 at 40 km.
  EXPECT_EQ(densityAtAltitude(o.density, 5e3), 0.0);
  EXPECT_DOUBLE_EQ(densityAtAltitude(o.density, 25e3), 1.0);
  EXPECT_DOUBLE_EQ(densityAtAltitude(o.density, 17.5e3), 0.5);
  EXPECT_DOUBLE_EQ(densityAtAltitude(o.density, 32.5e3), 0.5);
  EXPECT_EQ(densityAtAltitude(o.density, 45e3), 0.0);
}

TEST(Medium, GridDensityTrilinearAtTexelCentres) {
  const auto j = nlohmann::json::parse(R"({
    "name": "t", "bottom_radius_m": 1000, "top_radius_m": 2000, "solar_irradiance": 1.5,
    "ground_albedo": 0.3,
    "components": [ { "name": "fog", "sigma_s": 1e-3, "sigma_a": 1e-4,
                      "density": { "type": "grid", "nx": 2, "ny": 1, "nz": 1,
                                   "lo_m": [0, -10, 1000], "hi_m": [100, 10, 2000], "values": [1, 3] },
                      "phase": { "type": "henyey-greenstein", "g": 0.5 } } ] })");
  const Atmosphere a = atmosphereFromJson(j, {550});
  // Texel centres at x = 25 (1) and 75 (3); linear between, clamped outside them, 0 off the box.
  EXPECT_DOUBLE_EQ(componentDensity(a, 0, {50, 0, 1500}), 2.0);
  EXPECT_DOUBLE_EQ(componentDensity(a, 0, {10, 0, 1500}), 1.0);
  EXPECT_DOUBLE_EQ(componentDensity(a, 0, {90, 0, 1500}), 3.0);
  EXPECT_EQ(componentDensity(a, 0, {150, 0, 1500}), 0.0);
  EXPECT_DOUBLE_EQ(sigmaS(a, {50, 0, 1500})[0], 2e-3);
  EXPECT_DOUBLE_EQ(sigmaT(a, {50, 0, 1500})[0], 2.2e-3);
  EXPECT_FALSE(isSphericallySymmetric(a));
}

}  // namespace
}  // namespace sky::ref
