// sky-render end to end, each backend in its own process (one backend per process): outputs
// complete, stats JSON with the plan, and EGL and OSMesa agreeing on the same image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "sky/image.h"
#include "sky/lighting.h"

namespace {

namespace fs = std::filesystem;

class CliRenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sky-cli-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  int render(const std::string& args) {
    const std::string cmd = std::string(SKY_RENDER_EXE) + " " + args + " > " + (dir_ / "stdout.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const std::string kSmallScene = "--width 96 --height 48 --projection equirect --sun-zenith 70 --camera-altitude 500";
const std::string kBruteForce = " --method brute_force";

TEST_F(CliRenderTest, WritesExrPngAndStats) {
  ASSERT_EQ(render(kSmallScene + " --out " + path("a.exr") + " --out " + path("a.png") + " --stats " + path("s.json")), 0);
  const sky::Image exr = sky::readImageFile(path("a.exr"));
  EXPECT_EQ(exr.width, 96);
  EXPECT_EQ(exr.height, 48);
  // The radiance (R, G, B at 680, 550, 440 nm) and the displayed colour (srgb.*: linear sRGB,
  // Y in cd m^-2) = radianceToLinearSrgb(the scene's sun zenith and camera altitude) of the
  // radiance, pixel by pixel.
  ASSERT_EQ(exr.channels, 6);
  ASSERT_EQ(exr.channel_names.size(), 6u);
  int at[6];
  const char* names[6] = {"R", "G", "B", "srgb.R", "srgb.G", "srgb.B"};
  for (int k = 0; k < 6; ++k) {
    at[k] = -1;
    for (int c = 0; c < 6; ++c)
      if (exr.channel_names[static_cast<size_t>(c)] == names[k]) at[k] = c;
    ASSERT_GE(at[k], 0) << names[k];
  }
  const glm::dmat3 m = sky::radianceToLinearSrgb(70.0 * std::numbers::pi / 180.0, 500.0);  // the camera is above the origin
  double max_rel = 0;
  for (int y = 0; y < exr.height; ++y) {
    for (int x = 0; x < exr.width; ++x) {
      const glm::dvec3 L(exr.at(x, y, at[0]), exr.at(x, y, at[1]), exr.at(x, y, at[2]));
      const glm::dvec3 want = m * L;
      for (int c = 0; c < 3; ++c) {
        const double got = exr.at(x, y, at[3 + c]);
        max_rel = std::max(max_rel, std::abs(got - want[c]) / std::max(std::abs(want[c]), 1e-6));
      }
    }
  }
  EXPECT_LE(max_rel, 1e-5);  // float rounding of a 3-term sum
  const sky::Image png = sky::readImageFile(path("a.png"));
  EXPECT_EQ(png.width, 96);
  std::ifstream in(path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  EXPECT_EQ(stats["backend"], "egl-surfaceless");
  // The plan: the LUTs on their changes, the sky and the tone mapping every frame; a steady frame
  // runs only those two (the LUTs were built in the warm-up frame).
  ASSERT_EQ(stats["plan"].size(), 6u);
  const nlohmann::json& sky = stats["plan"][4];
  EXPECT_EQ(sky["name"], "sky");
  EXPECT_EQ(sky["schedule"], "every_frame");
  EXPECT_EQ(sky["defines"]["SKY_EQUIRECT"], "1");
  EXPECT_EQ(sky["defines"]["SKY_PER_PIXEL_MARCH"], "0");
  EXPECT_EQ(stats["plan"][0]["schedule"], "atmosphere_change");
  EXPECT_EQ(stats["plan"][3]["name"], "sky_view_lut");
  EXPECT_EQ(stats["plan"][3]["schedule"], "sky_view_change");
  EXPECT_EQ(stats["plan"][5]["name"], "tonemap");
  ASSERT_EQ(stats["passes"].size(), 2u);
  EXPECT_EQ(stats["passes"][0]["name"], "sky");
  EXPECT_EQ(stats["passes"][1]["name"], "tonemap");
  EXPECT_GT(stats["passes"][0]["gpu_ms"].get<double>(), 0.0);
  // No temporary file is left beside the outputs.
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_NE(e.path().filename().string().rfind(".tmp", 0), 0u) << e.path();
  }
}

TEST_F(CliRenderTest, ExrOnlyPlansNoTonemap) {
  ASSERT_EQ(render(kSmallScene + " --stats " + path("s.json") + " --out " + path("a.exr")), 0);
  std::ifstream in(path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  for (const nlohmann::json& p : stats["plan"]) EXPECT_NE(p["name"], "tonemap");
  ASSERT_EQ(stats["passes"].size(), 1u);
  EXPECT_EQ(stats["passes"][0]["name"], "sky");
}

TEST_F(CliRenderTest, RebuildLutsTimesEveryLutPass) {
  ASSERT_EQ(render(kSmallScene + " --rebuild-luts --stats " + path("s.json") + " --out " + path("a.exr")), 0);
  std::ifstream in(path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  std::vector<std::string> names;
  for (const auto& p : stats["passes"]) names.push_back(p["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"transmittance_lut", "multiple_scattering_lut", "irradiance_lut",
                                             "sky_view_lut", "sky"}));
}

TEST_F(CliRenderTest, CameraAboveTheAtmospherePlansNoSkyViewLut) {
  ASSERT_EQ(render("--width 32 --height 16 --camera-altitude 400000 --rebuild-luts --stats " + path("s.json") +
                   " --out " + path("a.exr")), 0);
  std::ifstream in(path("s.json"));
  const nlohmann::json stats = nlohmann::json::parse(in);
  for (const auto& p : stats["plan"]) EXPECT_NE(p["name"], "sky_view_lut");
  EXPECT_EQ(stats["plan"].back()["defines"]["SKY_PER_PIXEL_MARCH"], "1");
}

// Both backends are Mesa's llvmpipe here, but they are separate contexts, loaders and
// libraries; the tolerance allows for a different code generation of exp/pow (1e-5 relative),
// far below the 1e-3 accuracy the sky is checked to.
TEST_F(CliRenderTest, EglAndOSMesaProduceTheSameImage) {
  ASSERT_EQ(render("--backend egl " + kSmallScene + " --out " + path("egl.exr")), 0);
  ASSERT_EQ(render("--backend osmesa " + kSmallScene + " --out " + path("osmesa.exr")), 0);
  const sky::Image a = sky::readImageFile(path("egl.exr"));
  const sky::Image b = sky::readImageFile(path("osmesa.exr"));
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  double max_rel = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    ASSERT_TRUE(std::isfinite(a.pixels[i]) && std::isfinite(b.pixels[i]));
    const double denom = std::max(std::abs(static_cast<double>(a.pixels[i])), 1e-12);
    max_rel = std::max(max_rel, std::abs(static_cast<double>(a.pixels[i]) - b.pixels[i]) / denom);
  }
  EXPECT_LE(max_rel, 1e-5);
  std::printf("EGL vs OSMesa: max relative difference %.3g over %zu values\n", max_rel, a.pixels.size());
}

TEST_F(CliRenderTest, SceneFileIsReadAndFlagsOverrideIt) {
  std::ofstream(path("scene.json")) << R"({"sun": {"zenith_deg": 45}, "width": 20, "height": 10,
      "camera": {"projection": "equirect"}})";
  ASSERT_EQ(render("--scene " + path("scene.json") + " --width 30 --out " + path("a.exr")), 0);
  const sky::Image img = sky::readImageFile(path("a.exr"));
  EXPECT_EQ(img.width, 30);
  EXPECT_EQ(img.height, 10);
}

TEST_F(CliRenderTest, UnknownSceneFieldIsRejected) {
  std::ofstream(path("scene.json")) << R"({"sun": {"zenit_deg": 45}})";
  EXPECT_EQ(render("--scene " + path("scene.json") + " --out " + path("a.exr")), 2);
  EXPECT_FALSE(fs::exists(path("a.exr")));
}

}  // namespace
