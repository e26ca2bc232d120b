// Presets against DESIGN.md section 6, the table parsers and their interpolation, and the
// JSON atmosphere format (round trip and error cases).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "sky/model/atmosphere_file.h"
#include "sky/model/color.h"
#include "sky/model/spectral_tables.h"

namespace sky::model {
namespace {

const std::vector<double> kRgb = {680, 550, 440};

const Component& find(const Atmosphere& a, const std::string& name) {
  for (const auto& c : a.components)
    if (c.name == name) return c;
  throw std::runtime_error("no component " + name);
}

void expectRel(double got, double want, double tol) { EXPECT_NEAR(got, want, tol * std::abs(want)) << want; }

TEST(AtmospherePresets, EarthMatchesDesignAt680_550_440) {
  const Atmosphere a = loadPreset("earth", kRgb);
  EXPECT_EQ(a.bottom_radius_m, 6360e3);
  EXPECT_EQ(a.top_radius_m, 6420e3);
  EXPECT_EQ(a.sun_angular_radius_rad, 0.004675);
  const double rayleigh[] = {5.802e-6, 13.558e-6, 33.100e-6};
  const double ozone[] = {0.650e-6, 1.881e-6, 0.085e-6};
  const double solar[] = {1.474, 1.8504, 1.91198};
  const Component& r = find(a, "rayleigh");
  const Component& m = find(a, "mie");
  const Component& o = find(a, "ozone");
  for (size_t l = 0; l < 3; ++l) {
    expectRel(r.sigma_s[l], rayleigh[l], 5e-4);  // DESIGN gives 4-5 digits
    EXPECT_EQ(r.sigma_a[l], 0.0);
    expectRel(o.sigma_a[l], ozone[l], 5e-3);
    EXPECT_EQ(o.sigma_s[l], 0.0);
    expectRel(a.solar_irradiance[l], solar[l], 1e-12);
    expectRel(m.sigma_s[l], 3.996e-6, 1e-12);
    expectRel(m.sigma_a[l] + m.sigma_s[l], 4.44e-6, 1e-12);
    EXPECT_EQ(a.ground_albedo[l], 0.1);
  }
  EXPECT_EQ(r.density.kind, DensityProfile::Kind::Exponential);
  EXPECT_EQ(r.density.scale_height_m, 8000.0);
  EXPECT_EQ(m.density.scale_height_m, 1200.0);
  EXPECT_EQ(m.phase.kind, PhaseFunction::Kind::CornetteShanks);
  EXPECT_EQ(m.phase.g, 0.8);
  EXPECT_EQ(r.phase.kind, PhaseFunction::Kind::Rayleigh);
  // Ozone tent: 0 below 10 km, peak 1 at 25 km, 0 at 40 km (evaluated: tests/reference/medium_test.cpp).
  EXPECT_EQ(o.density.kind, DensityProfile::Kind::Layers);
  EXPECT_EQ(o.density.layer_altitude_m, (std::vector<double>{10e3, 25e3, 40e3}));
  EXPECT_EQ(o.density.layer_density, (std::vector<double>{0, 1, 0}));
}

TEST(AtmospherePresets, EarthOzoneEqualsTheTablesPeakColumn) {
  // The JSON multiplies the Bremen cross-section by 5.374e18 m^-3; the table also lists the
  // product: both must agree at every 10 nm sample.
  const auto& peak = tabulatedSpectrum("bruneton2017", "ozone_abs_ext_at_peak_per_m");
  const Atmosphere a = loadPreset("earth", peak.wavelengths_nm);
  const Component& o = find(a, "ozone");
  for (size_t i = 0; i < peak.values.size(); ++i) expectRel(o.sigma_a[i], peak.values[i], 2e-6);
}

TEST(AtmospherePresets, ClearSky2016MatchesItsSource) {
  const Atmosphere a = loadPreset("clear-sky-2016", {360, 550, 800, 830});
  const Component& r = find(a, "rayleigh");
  const Component& m = find(a, "mie");
  // Penndorf at 360 nm, 0 C, times 273.16 / 288.16.
  expectRel(r.sigma_s[0], 7.045e-5 * 273.16 / 288.16, 1e-12);
  expectRel(r.sigma_s[3], 2.38e-6 * 273.16 / 288.16, 1e-12);
  // Mie: 0.04 (lambda / 1000 nm)^-0.8 / 1200 m, albedo 0.8.
  const double ext550 = 0.04 * std::pow(0.55, -0.8) / 1200;
  expectRel(m.sigma_s[1] + m.sigma_a[1], ext550, 1e-12);
  expectRel(m.sigma_s[1], 0.8 * ext550, 1e-12);
  EXPECT_EQ(m.phase.g, 0.7);
  EXPECT_EQ(a.components.size(), 2u);  // no ozone
  // Grass albedo: 0.018 at 360, 0.587 at 800 and held to 830 as clear-sky-models does.
  expectRel(a.ground_albedo[0], 0.018, 1e-12);
  expectRel(a.ground_albedo[2], 0.587, 1e-12);
  expectRel(a.ground_albedo[3], 0.587, 1e-12);
  // Solar: the bin starting at 360 nm.
  expectRel(a.solar_irradiance[0], 1.13419, 1e-12);
}

TEST(AtmospherePresets, OtherPresetsLoadAndStateTheirSource) {
  for (const auto& name : presetNames()) {
    SCOPED_TRACE(name);
    const Atmosphere a = loadPreset(name, kRgb);
    EXPECT_FALSE(a.components.empty());
    const auto j = nlohmann::json::parse(readPresetText(name));
    EXPECT_TRUE(j.contains("source"));
    EXPECT_GT(j["source"].get<std::string>().size(), 40u);
  }
  EXPECT_GE(presetNames().size(), 4u);
}

TEST(SpectralTables, ParsedWithSourceLines) {
  EXPECT_NE(tableSource("astm_g173").find("ASTM G-173"), std::string::npos);
  EXPECT_NE(tableSource("bruneton2017").find("precomputed_atmospheric_scattering"), std::string::npos);
  EXPECT_NE(tableSource("cie1931").find("CIE 1931"), std::string::npos);
  EXPECT_NE(tableSource("clear_sky_2016").find("clear-sky-models"), std::string::npos);
  const auto& etr = tabulatedSpectrum("astm_g173", "etr");
  EXPECT_EQ(etr.wavelengths_nm.front(), 280.0);
  EXPECT_EQ(etr.values.front(), 8.2e-2);
  const auto& solar = tabulatedSpectrum("clear_sky_2016", "solar_W_m2_nm");
  ASSERT_EQ(solar.values.size(), 40u);
  EXPECT_DOUBLE_EQ(solar.wavelengths_nm[1], 371.75);
  EXPECT_EQ(tabulatedSpectrum("clear_sky_2016", "grass_albedo").values.size(), 45u);
  EXPECT_EQ(tabulatedSpectrum("clear_sky_2016", "penndorf_rayleigh_0C_per_m").values.size(), 48u);
  EXPECT_EQ(tabulatedSpectrum("cie1931", "ybar").values.size(), 95u);
}

TEST(SpectralTables, LinearInterpolationAndRangeErrors) {
  const auto& s = tabulatedSpectrum("bruneton2017", "solar_irradiance_W_m2_nm");
  const auto v = interpolateSpectrum(s, {440, 445, 449.9}, "solar");
  EXPECT_EQ(v[0], 1.91198);
  EXPECT_DOUBLE_EQ(v[1], 0.5 * (1.91198 + 2.03474));
  EXPECT_NEAR(v[2], 1.91198 + 0.99 * (2.03474 - 1.91198), 1e-12);
  try {
    interpolateSpectrum(s, {350}, "solar_irradiance");
    FAIL() << "350 nm accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("solar_irradiance"), std::string::npos) << m;
    EXPECT_NE(m.find("360..830"), std::string::npos) << m;
  }
  EXPECT_THROW(loadPreset("earth", {300, 550}), std::invalid_argument);
  EXPECT_THROW(tabulatedSpectrum("bruneton2017", "nope"), std::invalid_argument);
  EXPECT_THROW(tabulatedSpectrum("nope", "x"), std::invalid_argument);
}

TEST(Color, LuminanceAndSrgbOfAFlatSpectrum) {
  // A flat 1 W m^-2 sr^-1 nm^-1 spectrum: Y = 683 * integral ybar = 683 * 106.857 (5 nm CIE
  // 1931 table summed, trapezoid) and D65-balanced sRGB would be near-equal channels (E white
  // is slightly pink: R > B).
  std::vector<double> wl, L;
  for (int l = 360; l <= 830; l += 5) {
    wl.push_back(l);
    L.push_back(1.0);
  }
  const Xyz c = spectralRadianceToXyz(wl, L);
  EXPECT_NEAR(c.y / 683.0, 106.857, 0.05);
  EXPECT_NEAR(luminance(wl, L), c.y, 1e-12);
  EXPECT_NEAR(c.x / c.y, 1.0, 0.002);  // equal-energy white: X = Y = Z
  EXPECT_NEAR(c.z / c.y, 1.0, 0.002);
  const auto rgb = xyzToLinearSrgb(c);
  EXPECT_GT(rgb[0], rgb[2]);
  // G row of the sRGB matrix applied to X = Y = Z: -0.9692660 + 1.8760108 + 0.0415560.
  EXPECT_NEAR(rgb[1] / c.y, 0.9483008, 0.003);
}

TEST(AtmosphereFile, RoundTripReproducesTheAtmosphere) {
  const std::vector<double> wl = {400, 500, 600, 700};
  for (const auto& name : presetNames()) {
    SCOPED_TRACE(name);
    const Atmosphere a = loadPreset(name, wl);
    const Atmosphere b = atmosphereFromJson(atmosphereToJson(a), wl);
    EXPECT_EQ(a.bottom_radius_m, b.bottom_radius_m);
    EXPECT_EQ(a.top_radius_m, b.top_radius_m);
    EXPECT_EQ(a.solar_irradiance, b.solar_irradiance);
    EXPECT_EQ(a.ground_albedo, b.ground_albedo);
    ASSERT_EQ(a.components.size(), b.components.size());
    for (size_t c = 0; c < a.components.size(); ++c) {
      EXPECT_EQ(a.components[c].sigma_a, b.components[c].sigma_a);
      EXPECT_EQ(a.components[c].sigma_s, b.components[c].sigma_s);
      EXPECT_EQ(a.components[c].density.kind, b.components[c].density.kind);
      EXPECT_EQ(a.components[c].density.scale_height_m, b.components[c].density.scale_height_m);
      EXPECT_EQ(a.components[c].density.layer_altitude_m, b.components[c].density.layer_altitude_m);
      EXPECT_EQ(a.components[c].phase.kind, b.components[c].phase.kind);
      EXPECT_EQ(a.components[c].phase.g, b.components[c].phase.g);
    }
  }
}

nlohmann::json minimal() {
  return nlohmann::json::parse(R"({
    "name": "t", "bottom_radius_m": 1000, "top_radius_m": 2000, "solar_irradiance": 1.5,
    "ground_albedo": 0.3,
    "components": [ { "name": "fog", "sigma_s": 1e-3, "sigma_a": 1e-4,
                      "density": { "type": "constant" }, "phase": { "type": "henyey-greenstein", "g": 0.5 } } ] })");
}

void expectRejected(const nlohmann::json& j, const std::string& must_name) {
  try {
    atmosphereFromJson(j, {550});
    FAIL() << "accepted: " << j.dump();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(must_name), std::string::npos) << e.what();
  }
}

TEST(AtmosphereFile, ErrorsNameTheFieldAndRange) {
  EXPECT_NO_THROW(atmosphereFromJson(minimal(), {550}));
  auto j = minimal();
  j["components"][0]["sigma_s"] = -1e-3;
  expectRejected(j, "components[0].sigma_s must be in [0, 1] m^-1 (got -0.001 at 550 nm)");
  j = minimal();
  j["top_radius_m"] = 900;
  expectRejected(j, "top_radius_m");
  j = minimal();
  j["components"][0]["density"] = {{"type", "exponential"}, {"scale_height_m", -5}};
  expectRejected(j, "components[0].density.scale_height_m must be in [1, 1e+07] m (got -5)");
  j = minimal();
  j["components"][0]["density"] = {{"type", "spiral"}};
  expectRejected(j, "components[0].density.type must be exponential|constant|layers|grid (got 'spiral')");
  j = minimal();
  j["components"][0]["density"] = {{"type", "layers"}, {"altitude_m", {0, 10, 5}}, {"density", {0, 1, 0}}};
  expectRejected(j, "strictly increasing");
  j = minimal();
  j["components"][0]["phase"]["g"] = 1.0;
  expectRejected(j, "components[0].phase.g must be in [-0.9999, 0.9999] (got 1)");
  j = minimal();
  j["ground_albedo"] = 1.5;
  expectRejected(j, "ground_albedo must be in [0, 1]");
  j = minimal();
  j["components"][0]["sigma_s"] = {{"table", {{"name", "bruneton2017"}, {"column", "mie_sca_per_m"}}}};
  try {
    atmosphereFromJson(j, {300});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed 360..830 nm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadPreset("venus", {550}), std::invalid_argument);
  try {
    loadPreset("venus", {550});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: clear-sky-2016, earth"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sky::model
