// The scene file's clouds object (docs/clouds.md section 7): fields read, unknown fields and
// out-of-range values rejected with the field's name, the layer checked against the atmosphere.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "sky/renderer.h"

namespace sky::test {
namespace {

std::string writeScene(const std::string& json) {
  const auto path = std::filesystem::temp_directory_path() / ("sky-cloud-scene-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << json;
  return path.string();
}

std::string errorOf(const std::string& json) {
  try {
    loadSceneFile(writeScene(json));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CloudSceneTest, ReadsEveryField) {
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

TEST(CloudSceneTest, RejectsBadFieldsNamingThem) {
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

class CloudSceneGlTest : public GlTest {};

TEST_F(CloudSceneGlTest, LayerMustBeBelowTheAtmosphereTop) {
  Renderer r(glContext());
  Scene s = smallCloudScene(4, 2);
  s.clouds.bottom_m = 20000;
  s.clouds.top_m = 30000;
  try {
    // The earth preset's top is 60 km: 30 km is allowed there. A planet whose atmosphere ends
    // lower is not tested here (no such preset); the check itself is exercised directly.
    r.setScene(s);
  } catch (const std::invalid_argument& e) {
    FAIL() << e.what();
  }
  EXPECT_THROW(validateSceneAgainstAtmosphere(s, 25000), std::invalid_argument);
  try {
    validateSceneAgainstAtmosphere(s, 25000);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clouds.top_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace sky::test
