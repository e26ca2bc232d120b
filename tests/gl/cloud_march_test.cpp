// cloud_march: the fragment and compute passes agree (one shared include), clouds show where
// they should, and the stiff cases stay finite and bounded: no NaN, Inf or negative radiance,
// T_c in [0, 1] (extinction 1 m^-1 over a km-scale layer, albedo 0.999 and 1, |g| = 0.9999,
// a camera inside a cloud, above the layer and at 400 km, the sun at and below the horizon).
// One renderer for the suite: the noise volumes are built once (seconds on llvmpipe).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "reference/cloud_scene.h"
#include "sky/renderer.h"

namespace sky::test {
namespace {

class CloudMarchTest : public GlTest {
 protected:
  static void SetUpTestSuite() {
    renderer_ = std::make_unique<Renderer>(glContext());
    const auto start = std::chrono::steady_clock::now();
    renderer_->setScene(smallCloudScene(8, 4));
    renderer_->renderFrame();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("first cloud frame (LUTs, noise volumes, weather map, shaders): %.0f ms\n", ms);
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  static Renderer& renderer() { return *renderer_; }

  // Renders `s` and returns the cloud layer; checks the composite too.
  static Image render(const Scene& s) {
    renderer().setScene(s);
    renderer().renderFrame();
    EXPECT_TRUE(finiteNonNegative(renderer().readRadiance())) << "composited radiance";
    return renderer().readCloudLayer();
  }

 private:
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> CloudMarchTest::renderer_;

void expectBounded(const CloudImageStats& st, const std::string& name) {
  EXPECT_TRUE(st.finite) << name;
  EXPECT_TRUE(st.non_negative) << name;
  EXPECT_TRUE(st.transmittance_in_range) << name;
}

TEST_F(CloudMarchTest, CloudsShowFromTheGroundAndDimTheSkyBehind) {
  Scene s = smallCloudScene();
  const Image layer = render(s);
  const CloudImageStats st = cloudImageStats(layer);
  expectBounded(st, "ground view");
  std::printf("ground view: %d of %d pixels cloudy, min T_c %.4f, max L_c %.4e\n", st.cloudy_pixels,
              layer.width * layer.height, st.min_transmittance, st.max_radiance);
  EXPECT_GT(st.cloudy_pixels, layer.width * layer.height / 10);
  EXPECT_LT(st.min_transmittance, 0.5f);
  EXPECT_GT(st.max_radiance, 0.0f);
  // The cloud distance lies in the shell's reach along the ray where there is cloud.
  const Image dist = renderer().readCloudDistance();
  for (int y = 0; y < layer.height; ++y) {
    for (int x = 0; x < layer.width; ++x) {
      if (layer.at(x, y, 3) < 0.99f) {
        EXPECT_GT(dist.at(x, y, 0), 1000.0f);
        EXPECT_LT(dist.at(x, y, 0), 400e3f);
      }
    }
  }
}

// Both passes run cloud_march.glsl on the same pixel centres, so they agree to float rounding
// of the compiled code paths; measured: identical on llvmpipe (max difference printed).
TEST_F(CloudMarchTest, FragmentAndComputePassesAgree) {
  Scene s = smallCloudScene();
  s.clouds.ms_octaves = 3;
  s.clouds.quality.pass = CloudPass::Fragment;
  const Image frag = render(s);
  ASSERT_TRUE(renderer().plan().has("cloud_march"));
  s.clouds.quality.pass = CloudPass::Compute;
  const Image comp = render(s);
  ASSERT_EQ(frag.pixels.size(), comp.pixels.size());
  double worst_rel = 0, worst_abs_T = 0;
  for (size_t i = 0; i < frag.pixels.size(); ++i) {
    const double a = frag.pixels[i], b = comp.pixels[i];
    if (i % 4 == 3) worst_abs_T = std::max(worst_abs_T, std::abs(a - b));
    else worst_rel = std::max(worst_rel, std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-6}));
  }
  std::printf("fragment vs compute: max relative L_c difference %.3e, max |dT_c| %.3e\n", worst_rel, worst_abs_T);
  EXPECT_LT(worst_rel, 1e-4);
  EXPECT_LT(worst_abs_T, 1e-5);
}

struct StiffCase {
  std::string name;
  std::function<void(Scene&)> apply;
};

TEST_F(CloudMarchTest, StiffCasesAreFiniteAndBounded) {
  const std::vector<StiffCase> cases = {
      {"extinction 1 m^-1", [](Scene& s) { s.clouds.extinction_per_m = 1.0; }},
      {"albedo 0.999, 8 octaves, powder", [](Scene& s) { s.clouds.ms_octaves = 8; s.clouds.powder = true; }},
      {"albedo 1", [](Scene& s) { s.clouds.albedo = 1.0; s.clouds.ms_attenuation = 1.0; s.clouds.ms_contribution = 1.0; }},
      {"g +0.9999 towards the sun", [](Scene& s) {
         s.clouds.g_forward = 0.9999; s.clouds.forward_weight = 1.0; s.camera.heading_deg = 0; s.camera.pitch_deg = 20;
       }},
      {"g -0.9999", [](Scene& s) { s.clouds.g_back = -0.9999; s.clouds.forward_weight = 0.0; }},
      {"droplet 5 um and 50 um", [](Scene& s) { s.clouds.phase = CloudPhase::Droplet; s.clouds.droplet_diameter_um = 5; }},
      {"droplet 50 um", [](Scene& s) { s.clouds.phase = CloudPhase::Droplet; s.clouds.droplet_diameter_um = 50; }},
      {"camera inside an overcast deck", [](Scene& s) { s.clouds.coverage = 1.0; s.camera.altitude_m = 2500; }},
      {"camera above the layer", [](Scene& s) { s.camera.altitude_m = 8000; s.camera.pitch_deg = -30; }},
      {"camera at 400 km", [](Scene& s) { s.camera.altitude_m = 400e3; s.camera.pitch_deg = -70; }},
      {"sun at the horizon", [](Scene& s) { s.sun.zenith_deg = 90; }},
      {"sun 120 deg (night)", [](Scene& s) { s.sun.zenith_deg = 120; }},
      {"no light steps, no ambient", [](Scene& s) { s.clouds.quality.light_steps = 0; s.clouds.ambient = false; }},
      {"one view step", [](Scene& s) { s.clouds.quality.steps = 1; }},
      {"camera on the ground looking down", [](Scene& s) { s.camera.altitude_m = 0; s.camera.pitch_deg = -30; }},
      {"layer at the ground", [](Scene& s) { s.clouds.bottom_m = 0; s.clouds.top_m = 800; s.camera.altitude_m = 100; }},
      {"half resolution", [](Scene& s) { s.clouds.quality.resolution_scale = 0.5; }},
      {"equirect", [](Scene& s) { s.camera.projection = Projection::Equirect; }},
      {"terrain in front (CLOUD_OPAQUE)", [](Scene& s) {
         s.terrain.enabled = true; s.terrain.cells = 16; s.camera.altitude_m = 3000; s.camera.pitch_deg = -10;
       }},
      {"per-pixel sky march", [](Scene& s) { s.sky.method = SkyMethod::PerPixel; }},
  };
  for (const StiffCase& c : cases) {
    Scene s = smallCloudScene(24, 14);
    c.apply(s);
    const Image layer = render(s);
    const CloudImageStats st = cloudImageStats(layer);
    std::printf("%-34s cloudy %3d/%d  min T_c %.3e  max L_c %.3e\n", c.name.c_str(), st.cloudy_pixels,
                layer.width * layer.height, st.min_transmittance, st.max_radiance);
    expectBounded(st, c.name);
  }
}

TEST_F(CloudMarchTest, InsideAnOvercastDeckTheViewIsCloud) {
  Scene s = smallCloudScene(16, 9);
  s.clouds.coverage = 1.0;
  s.camera.altitude_m = 2500;
  const CloudImageStats st = cloudImageStats(render(s));
  expectBounded(st, "inside");
  EXPECT_EQ(st.cloudy_pixels, 16 * 9);
}

// After ground sunset the tops still see the sun: at sun zenith 92 deg the planet hides the sun
// below ~3.9 km, not above; a camera at 3 km sees the tops of a layer reaching 6 km lit (the
// light march is skipped only where the planet hides the sun). Without the light march the
// sun term alone shows; with it, the descending sun ray crosses hundreds of km of the layer.
TEST_F(CloudMarchTest, CloudTopsStayLitAfterGroundSunset) {
  Scene s = smallCloudScene(24, 14);
  s.sun.zenith_deg = 92;
  s.clouds.top_m = 6000;
  s.clouds.coverage = 0.4;
  s.clouds.ambient = false;
  s.clouds.quality.light_steps = 0;
  s.camera.altitude_m = 3000;
  s.camera.heading_deg = 0;
  s.camera.pitch_deg = 30;
  const CloudImageStats lit = cloudImageStats(render(s));
  expectBounded(lit, "sun 92");
  s.clouds.quality.light_steps = 6;
  const CloudImageStats shadowed = cloudImageStats(render(s));
  expectBounded(shadowed, "sun 92, light march");
  std::printf("sun 92 deg from 3 km: cloudy %d, max L_c %.3e (no light march), %.3e (6 light steps)\n",
              lit.cloudy_pixels, lit.max_radiance, shadowed.max_radiance);
  EXPECT_GT(lit.cloudy_pixels, 0);
  EXPECT_GT(lit.max_radiance, 0.0f);
  // Sun far below the horizon and no ambient: no light at all.
  s.sun.zenith_deg = 120;
  EXPECT_EQ(cloudImageStats(render(s)).max_radiance, 0.0f);
}

// The composite L = L_sky T_c + AP(L_c): pixels the clouds leave clear (T_c = 1) are the sky
// exactly where the ray does not end on the ground; on the ground they are at most the clear
// scene's (the clouds' shadow only removes sun light: cloud_shadow_test.cpp checks by how much);
// opaque nearby clouds show their own radiance, dimmed and brightened by at most the atmosphere
// in front of them.
TEST_F(CloudMarchTest, CompositeKeepsClearPixelsAndShowsOpaqueClouds) {
  Scene s = smallCloudScene(32, 18);
  const Image layer = render(s);
  const Image with = renderer().readRadiance();
  const Image dist = renderer().readCloudDistance();
  s.clouds.enabled = false;
  renderer().setScene(s);
  renderer().renderFrame();
  const Image without = renderer().readRadiance();
  // Rays below the horizon's cosine (earth preset, R_g = 6360 km), with a margin of 1e-3 (a
  // pixel here spans 0.08 in cosine), end on the ground.
  const double r0 = 6360e3 + s.camera.altitude_m, mu_horizon = -std::sqrt(1 - (6360e3 / r0) * (6360e3 / r0));
  int clear = 0, opaque = 0, ground = 0;
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const float T = layer.at(x, y, 3);
      const bool on_ground =
          ref::cloudPixelDirection(ref::cloudCameraFromScene(s), ref::cloudSunFromScene(s), x, y).z < mu_horizon + 1e-3;
      for (int c = 0; c < 3; ++c) {
        const float L_c = layer.at(x, y, c), L = with.at(x, y, c), L_sky = without.at(x, y, c);
        if (T == 1.0f && on_ground) {
          EXPECT_LE(L, L_sky) << x << "," << y;
          EXPECT_GE(L, 0.0f) << x << "," << y;
        } else if (T == 1.0f) {
          EXPECT_EQ(L, L_sky) << x << "," << y;
        } else if (T == 0.0f && dist.at(x, y, 0) < 5000.0f) {
          // Within 5 km the atmosphere passes > 90% of L_c at 680 nm and adds less than the sky.
          EXPECT_GE(L, (c == 0 ? 0.9f : 0.5f) * L_c) << x << "," << y << " channel " << c;
          EXPECT_LE(L, L_c + L_sky) << x << "," << y << " channel " << c;
        }
      }
      clear += T == 1.0f && !on_ground;
      ground += T == 1.0f && on_ground;
      opaque += T == 0.0f && dist.at(x, y, 0) < 5000.0f;
    }
  }
  std::printf("composite: %d clear sky, %d clear ground and %d nearby opaque pixels checked\n", clear, ground, opaque);
  EXPECT_GT(clear, 0);
  EXPECT_GT(ground, 0);
  EXPECT_GT(opaque, 0);
}

// The shadow map lights the clouds like the light march it replaces: both integrate the same
// optical depth towards the sun (the map at 32 slices along 234 m texels, the march at 16
// growing steps); they agree on the mean radiance of the sunlit clouds to the map's blur
// (measured: the map 20-32% darker; bilinear texels average tau, and exp(-mean tau) <=
// mean exp(-tau)), and the map's images are bounded like the rest.
TEST_F(CloudMarchTest, ShadowMapLightsLikeTheLightMarch) {
  Scene s = smallCloudScene(32, 18);
  s.clouds.ambient = false;
  s.clouds.quality.light_steps = 16;
  const Image march = render(s);
  s.clouds.quality.shadow_map = true;
  const Image map = render(s);
  ASSERT_TRUE(renderer().plan().has("cloud_shadow_map"));
  expectBounded(cloudImageStats(map), "shadow map");
  double sum_march = 0, sum_map = 0;
  for (size_t i = 0; i < map.pixels.size(); ++i) {
    if (i % 4 == 1) {
      sum_march += march.pixels[i];
      sum_map += map.pixels[i];
    }
  }
  std::printf("mean L_c (550 nm): light march %.4e, shadow map %.4e (ratio %.3f)\n", sum_march / (32 * 18),
              sum_map / (32 * 18), sum_map / sum_march);
  EXPECT_GT(sum_map, 0.0);
  EXPECT_GT(sum_map / sum_march, 0.55);
  EXPECT_LT(sum_map / sum_march, 1.2);
}

// A ray that never crosses the shell does no cloud work: the sky above a layer seen from above
// is clear (T_c = 1 exactly, L_c = 0).
TEST_F(CloudMarchTest, RaysMissingTheShellAreClear) {
  Scene s = smallCloudScene(16, 9);
  s.camera.altitude_m = 8000;
  s.camera.pitch_deg = 50;
  s.camera.fov_deg = 40;
  const Image layer = render(s);
  for (size_t i = 0; i < layer.pixels.size(); ++i) EXPECT_EQ(layer.pixels[i], i % 4 == 3 ? 1.0f : 0.0f);
}

}  // namespace
}  // namespace sky::test
