// The scene description's field tables (luts/model/src/scene.cpp): every field read, unknown
// fields, wrong types, non-integers and out-of-range values rejected with the field's path,
// the defaults written and read back unchanged.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sky/scene.h"

namespace sky {
namespace {

std::string writeScene(const std::string& json) {
  const auto path = std::filesystem::temp_directory_path() / ("sky-cloud-scene-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << json;
  return path.string();
}

// The message without its "<file>: " prefix, which every message of a scene file has.
std::string withoutPrefix(const std::string& what, const std::string& prefix) {
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

std::string errorOf(const std::string& json) {
  const std::string path = writeScene(json);
  try {
    loadSceneFile(path);
  } catch (const std::invalid_argument& e) {
    return withoutPrefix(e.what(), path + ": ");
  }
  return "";
}

TEST(SceneFields, CloudsReadsEveryField) {
  const Scene s = loadSceneFile(writeScene(R"({"clouds": {"enabled": true, "bottom_m": 1000, "top_m": 3000,
      "coverage": 0.7, "cloud_type": 0.2, "type_variation": 0.1, "extinction_per_m": 0.05, "albedo": 1,
      "weather_period_m": 50000, "base_scale_m": 5000, "detail_scale_m": 500, "detail_strength": 0.4,
      "curl_distortion_m": 100, "offset_m": [1, 2], "wind_mps": [3, 4], "time_s": 5, "seed": 6,
      "phase": "droplet", "g_forward": 0.7, "g_back": -0.2, "forward_weight": 0.6, "droplet_diameter_um": 12,
      "ambient": false, "ms_octaves": 4, "ms_attenuation": 0.4, "ms_contribution": 0.3, "ms_eccentricity": 0.2,
      "powder": true, "quality": {"steps": 48, "light_steps": 3, "shadow_map": false, "shadow_map_size": 128,
      "resolution_scale": 0.5, "reprojection": false, "reprojection_pixels": 4, "pass": "compute"}}})"));
  const CloudsDesc& c = s.clouds;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.bottom_m, 1000);
  EXPECT_EQ(c.top_m, 3000);
  EXPECT_EQ(c.offset_m[1], 2);
  EXPECT_EQ(c.wind_mps[0], 3);
  EXPECT_EQ(c.seed, 6);
  EXPECT_EQ(c.phase, CloudPhase::Droplet);
  EXPECT_EQ(c.droplet_diameter_um, 12);
  EXPECT_FALSE(c.ambient);
  EXPECT_EQ(c.ms_octaves, 4);
  EXPECT_TRUE(c.powder);
  EXPECT_EQ(c.quality.steps, 48);
  EXPECT_EQ(c.quality.resolution_scale, 0.5);
  EXPECT_EQ(c.quality.reprojection_pixels, 4);
  EXPECT_EQ(c.quality.pass, CloudPass::Compute);
}

TEST(SceneFields, CloudsRejectsBadFieldsNamingThem) {
  EXPECT_EQ(errorOf(R"({"clouds": {"coverage": 2}})"), "clouds.coverage must be in [0, 1] (got 2)");
  EXPECT_EQ(errorOf(R"({"clouds": {"colour": 2}})"), "unknown field clouds.colour");
  EXPECT_EQ(errorOf(R"({"clouds": {"quality": {"stepz": 2}}})"), "unknown field clouds.quality.stepz");
  EXPECT_EQ(errorOf(R"({"clouds": {"bottom_m": 5000}})"), "clouds.bottom_m must be below clouds.top_m (got 5000 >= 4000)");
  EXPECT_EQ(errorOf(R"({"clouds": {"phase": "mie"}})"), "clouds.phase must be two_lobe_hg|droplet (got 'mie')");
  EXPECT_EQ(errorOf(R"({"clouds": {"ms_attenuation": 0}})"), "clouds.ms_attenuation must be in (0, 1] (got 0)");
  EXPECT_EQ(errorOf(R"({"clouds": {"quality": {"reprojection_pixels": 3}}})"),
            "clouds.quality.reprojection_pixels must be 1, 4 or 16 (got 3)");
  EXPECT_EQ(errorOf(R"({"clouds": {"g_forward": 1}})"), "clouds.g_forward must be in [-0.9999, 0.9999] (got 1)");
}

std::string textErrorOf(const std::string& json) {
  try {
    sceneFromJson(json, "scene.json");
  } catch (const std::invalid_argument& e) {
    return withoutPrefix(e.what(), "scene.json: ");
  }
  return "";
}

TEST(SceneFields, IntegersMustBeIntegersInRange) {
  EXPECT_EQ(textErrorOf(R"({"height": 64.7})"), "height must be an integer in [1, 8192] (got 64.7)");
  EXPECT_EQ(textErrorOf(R"({"height": true})"), "height must be an integer in [1, 8192] (got true)");
  EXPECT_EQ(textErrorOf(R"({"width": 4294967312})"), "width must be an integer in [1, 8192] (got 4294967312)");
  EXPECT_EQ(textErrorOf(R"({"width": 1e10})"), "width must be an integer in [1, 8192] (got 10000000000.0)");
  EXPECT_EQ(textErrorOf(R"({"width": -3})"), "width must be in [1, 8192] (got -3)");
  EXPECT_EQ(textErrorOf(R"({"clouds": {"seed": 4294967296}})"),
            "clouds.seed must be an integer in [0, 65535] (got 4294967296)");
  EXPECT_EQ(textErrorOf(R"({"sky": {"quality": {"sky_view_steps": "30"}}})"),
            "sky.quality.sky_view_steps must be an integer in [1, 1024] (got \"30\")");
}

TEST(SceneFields, TypesAndShapesAreChecked) {
  EXPECT_EQ(textErrorOf(R"({"camera": {"fov_deg": "wide"}})"),
            "camera.fov_deg must be a number in [1, 179] (got \"wide\")");
  EXPECT_EQ(textErrorOf(R"({"camera": {"fov_deg": 0.5}})"), "camera.fov_deg must be in [1, 179] (got 0.5)");
  EXPECT_EQ(textErrorOf(R"({"sky": {"sun_disc": 1}})"), "sky.sun_disc must be true or false (got 1)");
  EXPECT_EQ(textErrorOf(R"({"camera": {"projection": 3}})"), "camera.projection must be perspective|equirect (got 3)");
  EXPECT_EQ(textErrorOf(R"({"clouds": {"wind_mps": [1]}})"),
            "clouds.wind_mps must be an array of 2 numbers in [-200, 200] (got [1])");
  EXPECT_EQ(textErrorOf(R"({"terrain": {"albedo": [0.1, 2, 0.1]}})"), "terrain.albedo[1] must be in [0, 1] (got 2)");
  EXPECT_EQ(textErrorOf(R"({"sun": 5})"), "sun must be an object (got 5)");
  EXPECT_EQ(textErrorOf(R"([1, 2])"), "the scene must be an object (got [1,2])");
  EXPECT_EQ(textErrorOf(R"({"atmosphere": {"preset": 1}})"), "atmosphere.preset must be a string (got 1)");
  EXPECT_EQ(textErrorOf(R"({"sky": {"quality_level": "best"}})"),
            "sky.quality_level must be low|default|high (got 'best')");
}

TEST(SceneFields, SyntaxErrorsNameTheFileAndPositionWithoutLibraryText) {
  const std::string e = textErrorOf("{\"width\": 8,\n \"height\": }");
  EXPECT_EQ(e.rfind("height: line 2, column 12: syntax error", 0), 0u) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
}

TEST(SceneFields, DefaultsAndEveryFieldRoundTrip) {
  Scene s;
  EXPECT_NO_THROW(validateScene(s));
  s.clouds.enabled = true;
  s.clouds.seed = 17;
  s.clouds.offset_m[1] = -250.5;
  s.camera.projection = Projection::Equirect;
  s.sky.quality = atmosphereQualityLevel("low");
  s.terrain.albedo[2] = 0.5;
  s.width = 123;
  const Scene back = sceneFromJson(sceneToJson(s), "round trip");
  EXPECT_EQ(sceneToJson(back), sceneToJson(s));
  EXPECT_EQ(back.clouds, s.clouds);
  EXPECT_EQ(back.sky.quality, s.sky.quality);
  EXPECT_EQ(back.camera.projection, Projection::Equirect);
  EXPECT_EQ(back.width, 123);
}

TEST(SceneFields, ValidationNamesTheFieldOfAStructBuiltInCode) {
  Scene s;
  s.clouds.quality.steps = 0;
  try {
    validateScene(s);
    FAIL() << "accepted clouds.quality.steps = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "clouds.quality.steps must be in [1, 1024] (got 0)");
  }
  s = Scene{};
  s.camera.fov_deg = 179.5;
  EXPECT_THROW(validateScene(s), std::invalid_argument);
}

}  // namespace
}  // namespace sky
