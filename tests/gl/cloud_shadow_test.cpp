// Cloud shadows on the ground (sky.frag's planet ground, terrain.frag's sun term): under a deck
// the direct sun part of the ground's radiance drops by exp(-tau), tau the deck's optical depth
// along the sun ray from the ground point, computed here on the CPU from the reference's
// CloudField (luts/reference/cloud_field.h, double, 2 m midpoint steps) independently of the
// GPU's light march or shadow map. The camera is below the deck looking down, so no view ray
// crosses the layer (T_c = 1): the difference to the same scene without clouds is the shadow alone.
//
// Per pixel and channel, with L0 = no clouds, L_thin = a thin deck, L_thick = an opaque deck
// (tau ~ 40, e^-tau < 1e-17: the whole direct term removed):
//   direct = L0 - L_thick,   T_gpu = 1 - (L0 - L_thin) / direct,   compared with exp(-tau_cpu);
// `direct` itself is compared with T_view rho / pi E_sun T_sun(mu_g) mu_g from the reference
// atmosphere (transmittance by quadrature), so the shadow is taken off the right term.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "cloud_sun_depth.h"
#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "reference/cloud_scene.h"
#include "reference/transmittance.h"
#include "sky/frame_plan.h"
#include "sky/image.h"
#include "sky/renderer.h"
#include "sky/scene.h"

namespace sky::test {
namespace {

// A deck from 1500 to 4000 m, coverage 1 (overcast), over a camera at 500 m looking down at
// the ground in front of it, sun 40 deg from the zenith in the view's azimuth.
Scene deckScene(double extinction_per_m) {
  Scene s;
  s.width = 24;
  s.height = 14;
  s.sun.zenith_deg = 40;
  s.sun.azimuth_deg = 0;
  s.camera.altitude_m = 500;
  s.camera.heading_deg = 0;
  s.camera.pitch_deg = -60;
  s.camera.fov_deg = 40;
  s.sky.sun_disc = false;
  s.clouds.enabled = true;
  s.clouds.coverage = 1;
  s.clouds.extinction_per_m = extinction_per_m;
  s.clouds.quality.steps = 8;  // no view ray reaches the layer: the march finds no interval
  s.clouds.quality.light_steps = 64;
  return s;
}

Scene clearScene() {
  Scene s = deckScene(0.04);
  s.clouds.enabled = false;
  return s;
}

class CloudShadowTest : public GlTest {
 protected:
  static void SetUpTestSuite() { renderer_ = std::make_unique<Renderer>(glContext()); }
  static void TearDownTestSuite() { renderer_.reset(); }
  static Image render(const Scene& s) {
    renderer_->setScene(s);
    renderer_->renderFrame();
    return renderer_->readRadiance();
  }

  // The CPU side: per pixel, the sun optical depth of the deck from the ground point and the
  // direct part T_view rho / pi E_sun T_sun mu_g (channel c), for the scene's camera and sun.
  struct CpuGround {
    std::vector<double> tau;     // per pixel
    std::vector<double> direct;  // per pixel and channel
  };
  static CpuGround cpuGround(const Scene& s) {
    const ref::Atmosphere atm = ref::atmosphereFromScene(s);
    const double R = atm.bottom_radius_m;
    ref::CloudFieldOptions fo;
    const ref::CloudField field(ref::cloudParamsFromScene(s, R), fo);
    const ref::CloudCamera cam = ref::cloudCameraFromScene(s);
    const ref::CloudSun sun = ref::cloudSunFromScene(s);
    const ref::Vec3 sd = ref::cloudSunDirection(sun);
    const double h0 = s.camera.altitude_m;
    const double bottom = s.clouds.bottom_m, top = s.clouds.top_m;
    CpuGround g;
    for (int j = 0; j < s.height; ++j) {
      for (int i = 0; i < s.width; ++i) {
        const ref::Vec3 d = ref::cloudPixelDirection(cam, sun, i, j);
        // Ground: |(0, 0, R + h0) + t d| = R, the near root by the stable form c / q.
        const double r0 = R + h0, b = r0 * d.z, c = h0 * (2 * R + h0);
        const double disc = b * b - c;
        EXPECT_GE(disc, 0) << "pixel " << i << "," << j << " misses the ground";
        const double t = c / (-b + std::sqrt(std::max(disc, 0.0)));
        const ref::Vec3 p{t * d.x, t * d.y, h0 + t * d.z};  // world frame
        const ref::Vec3 n{p.x / R, p.y / R, (R + p.z) / R};
        const double mu_g = n.x * sd.x + n.y * sd.y + n.z * sd.z;
        g.tau.push_back(cloudSunOpticalDepth(field, p, sd, R, bottom, top));
        const ref::Spectrum T_view =
            ref::transmittanceBetween(atm, {0, 0, R + h0}, {p.x, p.y, R + p.z});
        const ref::Spectrum T_sun = ref::transmittanceToTop(atm, R, mu_g);
        for (int ch = 0; ch < 3; ++ch) {
          g.direct.push_back(T_view[ch] * atm.ground_albedo[ch] / std::numbers::pi * atm.solar_irradiance[ch] *
                             T_sun[ch] * mu_g);
        }
      }
    }
    return g;
  }

  struct ShadowError {
    double max_t_error = 0, mean_t_gpu = 0, mean_t_cpu = 0, max_direct_rel = 0;
  };
  // T_gpu against exp(-tau_cpu) and the GPU's direct part against the CPU's, over all pixels.
  static ShadowError compare(const Image& clear, const Image& thin, const Image& thick, const CpuGround& cpu,
                             const std::vector<double>& tau_scale) {
    ShadowError e;
    const int n = clear.width * clear.height;
    for (int p = 0; p < n; ++p) {
      const int x = p % clear.width, y = p / clear.width;
      const double T_cpu = std::exp(-cpu.tau[p] * tau_scale[0]);
      e.mean_t_cpu += T_cpu / n;
      for (int c = 0; c < 3; ++c) {
        const double direct = clear.at(x, y, c) - thick.at(x, y, c);
        const double T_gpu = 1 - (clear.at(x, y, c) - thin.at(x, y, c)) / direct;
        e.max_t_error = std::max(e.max_t_error, std::abs(T_gpu - T_cpu));
        e.mean_t_gpu += T_gpu / (3 * n);
        e.max_direct_rel = std::max(e.max_direct_rel, std::abs(direct / cpu.direct[3 * p + c] - 1));
      }
    }
    return e;
  }

 private:
  static std::unique_ptr<Renderer> renderer_;
};
std::unique_ptr<Renderer> CloudShadowTest::renderer_;

// The thin deck's extinction: tau ~ 0.5-1 (T ~ 0.4-0.6, where an error in tau shows most).
constexpr double kThin = 5e-4, kThick = 0.04;
// Bounds on |T_gpu - exp(-tau_cpu)| over the 24 x 14 pixels (mean T 0.616), measured on
// llvmpipe (EGL and OSMesa alike) and set at about 2.5x the measurement:
// - 64 light-march steps from the layer base: 1.0e-3 (the steps' midpoint rule on the 600 m
//   detail noise; the 16F volumes add <= 2^-11 tau T ~ 2e-4);
// - the 256^2 x 32 shadow map: 6.2e-3 (bilinear over 234 m texels, 32 slices on the line);
// - the default 6 light steps: 1.5e-2 (quadratic steps) / 1.6e-2 (geometric, b = 600 m), biased
//   high (mean T 0.621-0.623 vs 0.616: e^-tau is convex and the coarse steps err on tau at random).
constexpr double kLightMarch64Bound = 2.5e-3, kShadowMapBound = 1.5e-2, kSixStepBound = 4e-2;
// The direct part L0 - L_thick against T_view rho / pi E_sun T_sun mu_g by quadrature: 6.5e-5
// (transmittance LUT), 2.4e-5 (per-pixel march's own transmittance) measured.
constexpr double kDirectBound = 5e-4;

TEST_F(CloudShadowTest, GroundDirectTermDropsByTheDecksTransmittance) {
  const Image clear = render(clearScene());
  const Image thin = render(deckScene(kThin));
  const Image thick = render(deckScene(kThick));
  for (const Image* img : {&clear, &thin, &thick}) EXPECT_TRUE(finiteNonNegative(*img));
  const CpuGround cpu = cpuGround(deckScene(kThin));
  // The thick deck's T = e^-(80 tau_thin) < e^-30 < 1e-13 at the thinnest pixel (measured
  // tau_thin >= 0.458: 36.6), so L_thick = L0 - direct to well below the bounds below.
  EXPECT_GT(*std::min_element(cpu.tau.begin(), cpu.tau.end()) * kThick / kThin, 30);
  const ShadowError e = compare(clear, thin, thick, cpu, {1.0});
  std::printf("ground (sky-view LUT, 64-step light march): T_gpu mean %.4f, T_cpu mean %.4f, max |T_gpu - T_cpu| %.2e, "
              "direct part vs CPU max rel %.2e\n", e.mean_t_gpu, e.mean_t_cpu, e.max_t_error, e.max_direct_rel);
  EXPECT_GT(e.mean_t_cpu, 0.2);
  EXPECT_LT(e.mean_t_cpu, 0.8);
  EXPECT_LT(e.max_t_error, kLightMarch64Bound);
  EXPECT_LT(e.max_direct_rel, kDirectBound);
}

// Largest |a - b| / max(|b|, 1e-30) over all values.
double maxRelativeDifference(const Image& a, const Image& b) {
  double m = 0;
  for (size_t k = 0; k < a.pixels.size(); ++k) {
    m = std::max(m, std::abs(double(a.pixels[k]) - b.pixels[k]) / std::max(std::abs(double(b.pixels[k])), 1e-30));
  }
  return m;
}

// The same with the per-pixel march (sky.method per_pixel): the shadow multiplies the marched
// ground's sun term.
TEST_F(CloudShadowTest, PerPixelMarchGroundIsShadowedTheSameWay) {
  const auto with = [](Scene s) {
    s.sky.method = SkyMethod::PerPixel;
    return s;
  };
  const Image clear = render(with(clearScene()));
  const Image thin = render(with(deckScene(kThin)));
  const Image thick = render(with(deckScene(kThick)));
  for (const Image* img : {&clear, &thin, &thick}) EXPECT_TRUE(finiteNonNegative(*img));
  const ShadowError e = compare(clear, thin, thick, cpuGround(deckScene(kThin)), {1.0});
  std::printf("ground (per-pixel march, 64-step light march): T_gpu mean %.4f, T_cpu mean %.4f, max |dT| %.2e, "
              "direct vs CPU max rel %.2e\n", e.mean_t_gpu, e.mean_t_cpu, e.max_t_error, e.max_direct_rel);
  EXPECT_LT(e.max_t_error, kLightMarch64Bound);
  EXPECT_LT(e.max_direct_rel, kDirectBound);
}

// The demo terrain (flat: height_m 0, on the same sphere as the planet's ground to < 1 mm over
// this view) shadows its sun term by the same transmittance.
TEST_F(CloudShadowTest, TerrainSunTermIsShadowed) {
  const auto with = [](Scene s) {
    s.terrain.enabled = true;
    s.terrain.height_m = 0;
    return s;
  };
  const Image clear = render(with(clearScene()));
  const Image thin = render(with(deckScene(kThin)));
  const Image thick = render(with(deckScene(kThick)));
  for (const Image* img : {&clear, &thin, &thick}) EXPECT_TRUE(finiteNonNegative(*img));
  const ShadowError e = compare(clear, thin, thick, cpuGround(deckScene(kThin)), {1.0});
  std::printf("terrain (64-step light march): T_gpu mean %.4f, T_cpu mean %.4f, max |dT| %.2e\n", e.mean_t_gpu,
              e.mean_t_cpu, e.max_t_error);
  EXPECT_LT(e.max_t_error, kLightMarch64Bound);
}

// The shadow map (clouds.quality.shadow_map) and the default 6-step light march: the same
// shadow within their discretisation, measured here and reported.
TEST_F(CloudShadowTest, ShadowMapAndDefaultLightMarch) {
  const Image clear = render(clearScene());
  const CpuGround cpu = cpuGround(deckScene(kThin));
  {
    Scene thin = deckScene(kThin), thick = deckScene(kThick);
    thin.clouds.quality.shadow_map = thick.clouds.quality.shadow_map = true;
    const ShadowError e = compare(clear, render(thin), render(thick), cpu, {1.0});
    std::printf("ground (shadow map 256^2 x 32): T_gpu mean %.4f, T_cpu mean %.4f, max |dT| %.2e\n", e.mean_t_gpu,
                e.mean_t_cpu, e.max_t_error);
    EXPECT_LT(e.max_t_error, kShadowMapBound);
  }
  {
    Scene thin = deckScene(kThin), thick = deckScene(kThick);
    thin.clouds.quality.light_steps = thick.clouds.quality.light_steps = 6;
    const ShadowError e = compare(clear, render(thin), render(thick), cpu, {1.0});
    std::printf("ground (6-step light march): T_gpu mean %.4f, T_cpu mean %.4f, max |dT| %.2e\n", e.mean_t_gpu,
                e.mean_t_cpu, e.max_t_error);
    EXPECT_LT(e.max_t_error, kSixStepBound);
  }
}

// No cloud in the field (coverage 0): the ground, terrain and sky are the clear scene's to float
// rounding (T_cloud = e^0 = 1 exactly, T_c = 1: no subtraction, no composite).
TEST_F(CloudShadowTest, CloudlessFieldLeavesTheImageUnchanged) {
  for (const bool terrain : {false, true}) {
    for (const bool shadow_map : {false, true}) {
      Scene s = deckScene(kThick);
      s.camera.pitch_deg = -10;  // ground, horizon and sky
      s.camera.fov_deg = 60;
      s.terrain.enabled = terrain;
      s.clouds.coverage = 0;
      s.clouds.quality.shadow_map = shadow_map;
      const Image with_clouds = render(s);
      s.clouds.enabled = false;
      const Image without = render(s);
      EXPECT_TRUE(finiteNonNegative(with_clouds));
      EXPECT_LE(maxRelativeDifference(with_clouds, without), 1e-6) << "terrain " << terrain << " shadow map " << shadow_map;
    }
  }
}

const PlannedPass* find(const FramePlan& plan, const std::string& name) {
  for (const PlannedPass& p : plan.passes) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::string define(const PlannedPass& p, const std::string& key) {
  for (const auto& [k, v] : p.defines) {
    if (k == key) return v;
  }
  return "";
}

// The plan: the shadow lives in the sky and terrain permutations of cloudy scenes only; the
// cloud volumes and the shadow map are made before the terrain reads them.
TEST(CloudShadowPlanTest, PermutationsAndOrder) {
  Scene s = deckScene(kThin);
  s.terrain.enabled = true;
  s.clouds.quality.shadow_map = true;
  const FramePlan plan = planFrame(s, {});
  const PlannedPass* sky = find(plan, "sky");
  const PlannedPass* terrain = find(plan, "terrain");
  ASSERT_TRUE(sky && terrain);
  EXPECT_EQ(define(*sky, "SKY_CLOUDS"), "1");
  EXPECT_EQ(define(*sky, "CLOUD_SHADOW_MAP"), "1");
  EXPECT_EQ(define(*terrain, "TERRAIN_CLOUDS"), "1");
  EXPECT_EQ(define(*terrain, "CLOUD_SHADOW_MAP"), "1");
  EXPECT_EQ(terrain->samples_per_pixel, 64);  // the light march outside the map
  const auto at = [&](const std::string& n) { return find(plan, n) - plan.passes.data(); };
  EXPECT_LT(at("cloud_noise"), at("terrain"));
  EXPECT_LT(at("cloud_weather"), at("terrain"));
  EXPECT_LT(at("cloud_shadow_map"), at("terrain"));
  EXPECT_LT(at("terrain"), at("cloud_march"));  // the march ends on the terrain's depth

  s.clouds.enabled = false;
  const FramePlan clear = planFrame(s, {});
  EXPECT_EQ(define(*find(clear, "sky"), "SKY_CLOUDS"), "0");
  EXPECT_EQ(define(*find(clear, "sky"), "CLOUD_SHADOW_MAP"), "0");
  EXPECT_EQ(define(*find(clear, "terrain"), "TERRAIN_CLOUDS"), "0");
  EXPECT_EQ(find(clear, "terrain")->samples_per_pixel, 0);
  EXPECT_EQ(find(clear, "sky")->samples_per_pixel, 0);
}

// clouds.quality.shadow_atmosphere off plans nothing extra; on, the shadow map and the froxel
// permutation that reads it.
TEST(CloudShadowPlanTest, ShadowAtmosphereIsPlannedOnlyWhenOn) {
  Scene s = deckScene(kThin);
  s.terrain.enabled = true;
  const FramePlan off = planFrame(s, {});
  EXPECT_FALSE(off.has("cloud_shadow_map"));
  ASSERT_TRUE(find(off, "aerial_perspective_lut"));
  EXPECT_EQ(define(*find(off, "aerial_perspective_lut"), "AP_CLOUD_SHADOWS"), "0");
  s.clouds.quality.shadow_atmosphere = true;
  const FramePlan on = planFrame(s, {});
  EXPECT_TRUE(on.has("cloud_shadow_map"));
  EXPECT_EQ(define(*find(on, "aerial_perspective_lut"), "AP_CLOUD_SHADOWS"), "1");
  EXPECT_EQ(on.passes.size(), off.passes.size() + 1);
  // The march keeps its own light (quality.shadow_map decides that).
  EXPECT_EQ(define(*find(on, "cloud_march"), "CLOUD_SHADOW_MAP"), "0");
}

TEST(CloudShadowPlanTest, ShadowAtmosphereIsReadFromTheSceneFile) {
  const auto path = std::filesystem::temp_directory_path() / ("sky-cloud-shadow-" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << R"({"clouds": {"enabled": true, "quality": {"shadow_atmosphere": true}}})";
  EXPECT_TRUE(loadSceneFile(path.string()).clouds.quality.shadow_atmosphere);
  std::ofstream(path) << R"({"clouds": {"quality": {"shadow_atmosphere": 3}}})";
  EXPECT_THROW(loadSceneFile(path.string()), std::invalid_argument);
  std::filesystem::remove(path);
  EXPECT_FALSE(Scene{}.clouds.quality.shadow_atmosphere);
}

// Crepuscular rays: over the terrain the froxels' in-scattering under the deck is shadowed, so
// every pixel gets darker or stays (single scattering is only ever multiplied by T <= 1) and the
// image as a whole darker; a cloudless field changes nothing.
TEST_F(CloudShadowTest, ShadowAtmosphereDarkensTheAirUnderTheDeck) {
  Scene s = deckScene(kThin);
  s.terrain.enabled = true;
  s.terrain.height_m = 0;
  s.camera.pitch_deg = -5;  // long rays over the terrain: tens of km of shadowed air
  s.camera.fov_deg = 30;
  s.clouds.quality.light_steps = 6;
  const Image off = render(s);
  s.clouds.quality.shadow_atmosphere = true;
  const Image on = render(s);
  EXPECT_TRUE(finiteNonNegative(on));
  double sum_on = 0, sum_off = 0, worst = 0;
  for (size_t k = 0; k < on.pixels.size(); ++k) {
    sum_on += on.pixels[k];
    sum_off += off.pixels[k];
    worst = std::max(worst, (double(on.pixels[k]) - off.pixels[k]) / std::max(double(off.pixels[k]), 1e-30));
  }
  std::printf("shadow_atmosphere: image mean on / off %.4f, largest relative increase %.2e\n", sum_on / sum_off, worst);
  EXPECT_LE(worst, 1e-5);
  EXPECT_LT(sum_on / sum_off, 0.99);
  s.clouds.coverage = 0;
  const Image clear_on = render(s);
  s.clouds.quality.shadow_atmosphere = false;
  EXPECT_LE(maxRelativeDifference(clear_on, render(s)), 1e-6);
}

}  // namespace
}  // namespace sky::test
