// The atmosphere file limits (sky/model/atmosphere_file.h, namespace limits) are chosen so that
// every intermediate the GPU computes in float stays finite. Checked here: atmospheres made of
// the smallest and the largest accepted values (radii, thickness, sun size, irradiance,
// coefficients, densities, scale heights, layer altitudes, asymmetries), read from files like a
// user's, rendered by every sky method (LUT with both multiple-scattering models, per-pixel,
// brute force) from the ground and from above the top, with the sun overhead and below the
// horizon: every pixel of the radiance and of the tone-mapped image finite and non-negative. And
// one step beyond each limit is refused by the reader.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "gl_test_env.h"
#include "sky/model/atmosphere_file.h"

namespace sky::test {
namespace {

namespace L = sky::model::limits;
using nlohmann::json;

json component(double sigma_s, double sigma_a, json density, json phase) {
  return {{"sigma_s", sigma_s}, {"sigma_a", sigma_a}, {"density", std::move(density)}, {"phase", std::move(phase)}};
}
json exponential(double h) { return {{"type", "exponential"}, {"scale_height_m", h}}; }
json constant() { return {{"type", "constant"}}; }
json layers(std::vector<double> alt, std::vector<double> rho) {
  return {{"type", "layers"}, {"altitude_m", alt}, {"density", rho}};
}
json hg(double g) { return {{"type", "henyey-greenstein"}, {"g", g}}; }

json atmosphere(double bottom, double thickness, double sun_radius, double irradiance, double albedo,
                std::vector<json> components) {
  return {{"name", "limits"},
          {"bottom_radius_m", bottom},
          {"top_radius_m", bottom + thickness},
          {"sun_angular_radius_rad", sun_radius},
          {"solar_irradiance", irradiance},
          {"ground_albedo", albedo},
          {"components", components}};
}

const double kS = L::kCoefficientPerM.hi, kE = L::kSolarIrradiance.hi, kD = L::kDensity.hi;
const double kG = L::kAsymmetry.hi, kHmin = L::kScaleHeightM.lo, kHmax = L::kScaleHeightM.hi;

// Every coefficient, density and asymmetry at a limit, in the 4 components the GPU takes.
std::vector<json> extremeComponents(double thickness) {
  const double top_layer = std::min(thickness, L::kLayerAltitudeM.hi);
  return {component(kS, 0, exponential(kHmax), hg(kG)),
          component(kS, kS, exponential(kHmin), {{"type", "two-lobe-hg"}, {"g", kG}, {"g_back", -kG}, {"weight", 0.5}}),
          component(kS, 0, layers({L::kLayerAltitudeM.lo, 0.5 * top_layer, top_layer}, {kD, kD, 0}),
                    {{"type", "cornette-shanks"}, {"g", -kG}}),
          component(1e-300, 1e-300, constant(), {{"type", "rayleigh"}})};
}

struct LimitCase {
  std::string name;
  json atmosphere;
};

std::vector<LimitCase> cases() {
  const double Rmin = L::kBottomRadiusM.lo, Rmax = L::kBottomRadiusM.hi;
  const double Tmin = L::kThicknessM.lo, Tmax = L::kThicknessM.hi;
  const double Amin = L::kSunAngularRadiusRad.lo, Amax = L::kSunAngularRadiusRad.hi;
  return {
      {"largest planet, thickest atmosphere, densest media, brightest and largest sun",
       atmosphere(Rmax, Tmax, Amax, kE, 1, extremeComponents(Tmax))},
      {"largest planet, thinnest atmosphere, densest media, smallest sun",
       atmosphere(Rmax, Tmin, Amin, kE, 1, extremeComponents(Tmin))},
      {"smallest planet, thickest atmosphere, densest media", atmosphere(Rmin, Tmax, Amin, kE, 1, extremeComponents(Tmax))},
      {"smallest planet, thinnest atmosphere, densest media", atmosphere(Rmin, Tmin, Amax, kE, 0, extremeComponents(Tmin))},
      {"smallest everything: no light, empty media",
       atmosphere(Rmin, Tmin, Amin, 0, 0, {component(0, 0, exponential(kHmin), hg(-kG))})},
      {"earth-sized, clear (the smallest coefficients that are not 0)",
       atmosphere(6.36e6, 6e4, 0.004675, kE, 0.3, {component(1e-300, 0, exponential(8000), {{"type", "rayleigh"}})})},
  };
}

struct LimitView {
  const char* what;
  SkyMethod method;
  MultipleScatteringModel model;
  bool above;  // the camera above the top of the atmosphere (else 1 m above the ground)
  double sun_zenith_deg;
};

const LimitView kViews[] = {
    {"LUT directional, ground, sun overhead", SkyMethod::Lut, MultipleScatteringModel::Directional, false, 0},
    {"LUT directional, ground, sun below the horizon", SkyMethod::Lut, MultipleScatteringModel::Directional, false, 100},
    {"LUT Hillaire, ground", SkyMethod::Lut, MultipleScatteringModel::Hillaire, false, 45},
    {"LUT directional, above the top", SkyMethod::Lut, MultipleScatteringModel::Directional, true, 60},
    {"per-pixel, ground", SkyMethod::PerPixel, MultipleScatteringModel::Directional, false, 80},
    {"brute force, ground", SkyMethod::BruteForce, MultipleScatteringModel::Directional, false, 30},
    {"brute force, above the top", SkyMethod::BruteForce, MultipleScatteringModel::Directional, true, 90},
};

class AtmosphereLimitsTest : public GlTest {};

TEST_F(AtmosphereLimitsTest, TheSmallestAndLargestAcceptedValuesRenderFinite) {
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("sky-atmosphere-limits-" + std::to_string(::getpid()) + ".json")).string();
  Renderer renderer(glContext());
  int images = 0;
  for (const LimitCase& c : cases()) {
    std::ofstream(file) << c.atmosphere.dump(2);
    const double thickness = c.atmosphere["top_radius_m"].get<double>() - c.atmosphere["bottom_radius_m"].get<double>();
    for (const LimitView& v : kViews) {
      SCOPED_TRACE(c.name + " / " + v.what);
      Scene s;
      s.atmosphere = {"", file};
      s.width = 24;
      s.height = 12;
      s.camera.projection = Projection::Equirect;
      s.camera.altitude_m = v.above ? std::min(thickness * 1.5, 1e8) : 1.0;
      s.sun.zenith_deg = v.sun_zenith_deg;
      s.sky.method = v.method;
      s.sky.multiple_scattering = v.model;
      s.sky.quality = atmosphereQualityLevel("low");
      s.sky_march.primary_steps = 8;
      s.sky_march.light_steps = 4;
      s.exposure.ev100 = -10;  // the brightest exposure: the tone mapping's largest inputs
      renderer.setScene(s, OutputRequest{true});
      renderer.renderFrame();
      for (const Image& img : {renderer.readRadiance(), renderer.readTonemapped()}) {
        size_t bad = 0;
        for (float x : img.pixels) bad += std::isfinite(x) && x >= 0 ? 0 : 1;
        ASSERT_EQ(bad, 0u) << "of " << img.pixels.size() << " values";
        ++images;
      }
    }
  }
  std::filesystem::remove(file);
  std::printf("%d images of %zu limit atmospheres x %zu views: every value finite and >= 0\n", images, cases().size(),
              std::size(kViews));
}

TEST_F(AtmosphereLimitsTest, OneStepBeyondEachLimitIsRefused) {
  const std::vector<double> wl = {680, 550, 440};
  auto refused = [&](json j, const std::string& field) {
    try {
      model::atmosphereFromJson(j, wl);
      ADD_FAILURE() << "accepted " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  const json base = cases().front().atmosphere;
  EXPECT_NO_THROW(model::atmosphereFromJson(base, wl));
  json j = base;
  j["bottom_radius_m"] = L::kBottomRadiusM.hi * 1.001;
  j["top_radius_m"] = j["bottom_radius_m"].get<double>() + 1e4;
  refused(j, "bottom_radius_m");
  j = base;
  j["top_radius_m"] = j["bottom_radius_m"].get<double>() + L::kThicknessM.hi * 1.001;
  refused(j, "top_radius_m");
  j = base;
  j["sun_angular_radius_rad"] = L::kSunAngularRadiusRad.lo * 0.999;
  refused(j, "sun_angular_radius_rad");
  j = base;
  j["solar_irradiance"] = kE * 1.001;
  refused(j, "solar_irradiance");
  j = base;
  j["components"][0]["sigma_s"] = kS * 1.001;
  refused(j, "components[0].sigma_s");
  j = base;
  j["components"][1]["density"]["scale_height_m"] = kHmin * 0.999;
  refused(j, "components[1].density.scale_height_m");
  j = base;
  j["components"][2]["density"]["density"][0] = kD * 1.001;
  refused(j, "components[2].density.density[0]");
  j = base;
  j["components"][0]["phase"]["g"] = 0.99991;
  refused(j, "components[0].phase.g");
}

}  // namespace
}  // namespace sky::test
