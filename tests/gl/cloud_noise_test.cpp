// cloud_noise and cloud_weather: planned once per seed (the plan shows it; nothing is rebuilt
// while the seed stays), no cloud pass and no cloud texture for a scene without clouds, volumes
// in their ranges, and a few texels against a direct double-precision evaluation of the
// contract's formulas (docs/clouds.md sections 2-4; 16F storage: 2^-11 relative).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cloud_test_scene.h"
#include "gl_test_env.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class CloudNoiseTest : public GlTest {};

// --- The contract's hash and noise, written again here in double (tests only). ---
using U3 = std::array<uint32_t, 3>;
U3 pcg3d(U3 v) {
  for (auto& x : v) x = x * 1664525u + 1013904223u;
  v[0] += v[1] * v[2]; v[1] += v[2] * v[0]; v[2] += v[0] * v[1];
  for (auto& x : v) x ^= x >> 16u;
  v[0] += v[1] * v[2]; v[1] += v[2] * v[0]; v[2] += v[0] * v[1];
  return v;
}
int wrap(int i, int P) { return ((i % P) + P) % P; }
U3 latticeHash(int x, int y, int z, int P, uint32_t seed, U3 S) {
  return pcg3d({static_cast<uint32_t>(wrap(x, P)) + seed + S[0], static_cast<uint32_t>(wrap(y, P)) + 2 * seed + S[1],
                static_cast<uint32_t>(wrap(z, P)) + 3 * seed + S[2]});
}
double fade(double t) { return t * t * t * (t * (6 * t - 15) + 10); }
double perlin(double x, double y, double z, int P, uint32_t seed, U3 S) {
  static const int G[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1},
                               {1, 0, -1}, {-1, 0, -1}, {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y)), iz = static_cast<int>(std::floor(z));
  const double fx = x - ix, fy = y - iy, fz = z - iz;
  double v = 0;
  for (int c = 0; c < 8; ++c) {
    const int kx = c & 1, ky = (c >> 1) & 1, kz = (c >> 2) & 1;
    const U3 h = latticeHash(ix + kx, iy + ky, iz + kz, P, seed, S);
    const int* g = G[h[0] % 12u];
    const double d = g[0] * (fx - kx) + g[1] * (fy - ky) + g[2] * (fz - kz);
    v += (kx ? fade(fx) : 1 - fade(fx)) * (ky ? fade(fy) : 1 - fade(fy)) * (kz ? fade(fz) : 1 - fade(fz)) * d;
  }
  return v;
}
double pfbm(double x, double y, double z, int P, int n, uint32_t seed, U3 S) {
  double sum = 0, norm = 0, a = 1, f = 1;
  for (int o = 0; o < n; ++o, a *= 0.5, f *= 2) {
    sum += a * perlin(f * x, f * y, f * z, static_cast<int>(f) * P, seed, S);
    norm += a;
  }
  return sum / norm;
}
double worley(double x, double y, double z, int P, uint32_t seed, U3 S) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y)), iz = static_cast<int>(std::floor(z));
  double best = 1e30;
  for (int c = 0; c < 27; ++c) {
    const int jx = ix + c % 3 - 1, jy = iy + (c / 3) % 3 - 1, jz = iz + c / 9 - 1;
    const U3 h = latticeHash(jx, jy, jz, P, seed, S);
    auto u = [](uint32_t k) { return static_cast<double>(k >> 8) * std::ldexp(1.0, -24); };
    const double dx = x - (jx + u(h[0])), dy = y - (jy + u(h[1])), dz = z - (jz + u(h[2]));
    best = std::min(best, dx * dx + dy * dy + dz * dz);
  }
  return std::clamp(1 - std::sqrt(best), 0.0, 1.0);
}
double wfbm(double x, double y, double z, int F, uint32_t seed, U3 S) {
  return 0.625 * worley(F * x, F * y, F * z, F, seed, S) + 0.25 * worley(2 * F * x, 2 * F * y, 2 * F * z, 2 * F, seed, S) +
         0.125 * worley(4 * F * x, 4 * F * y, 4 * F * z, 4 * F, seed, S);
}
const U3 kWorley{101, 211, 307}, kCov{401, 503, 601};

Scene noiseScene(int seed) {
  Scene s = smallCloudScene(4, 2);
  s.clouds.seed = seed;
  return s;
}

TEST_F(CloudNoiseTest, NoCloudsPlansNoCloudPassAndAllocatesNoCloudTexture) {
  Scene s;
  s.width = 16;
  s.height = 8;
  Renderer r(glContext());
  r.setScene(s);
  r.renderFrame();
  for (const PlannedPass& p : r.plan().passes) EXPECT_EQ(p.name.rfind("cloud", 0), std::string::npos) << p.name;
  for (const std::string& t : sky::testing::allocatedTextures(r)) EXPECT_EQ(t.rfind("cloud", 0), std::string::npos) << t;
  EXPECT_THROW(r.readCloudLayer(), std::logic_error);
}

TEST_F(CloudNoiseTest, VolumesAreBuiltOncePerSeedAndMatchTheContract) {
  Renderer r(glContext());
  r.setScene(noiseScene(7));
  ASSERT_TRUE(r.plan().has("cloud_noise"));
  ASSERT_TRUE(r.plan().has("cloud_weather"));
  const auto start = std::chrono::steady_clock::now();
  for (const PassTime& t : r.renderFrame()) std::printf("  first frame: %-24s %8.1f ms\n", std::string(t.name).c_str(), t.cpu_ms);
  std::printf("first cloud frame: %.0f ms\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  for (const char* name : {"cloud_base_noise", "cloud_detail_noise", "cloud_curl_noise", "cloud_weather", "cloud_layer"}) {
    const auto names = sky::testing::allocatedTextures(r);
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  // Nothing changed, or only fields the volumes do not depend on: no regeneration.
  r.renderFrame();
  EXPECT_FALSE(passDue(r, "cloud_noise"));
  EXPECT_FALSE(passDue(r, "cloud_weather"));
  EXPECT_TRUE(passDue(r, "cloud_march"));
  Scene changed = noiseScene(7);
  changed.clouds.coverage = 0.3;
  changed.clouds.time_s = 100;
  r.setScene(changed);
  EXPECT_FALSE(passDue(r, "cloud_noise"));
  r.renderFrame();
  EXPECT_FALSE(passDue(r, "cloud_noise"));

  // Ranges.
  const sky::testing::VolumeImage base = sky::testing::readCloudVolume(r, "cloud_base_noise");
  ASSERT_EQ(base.width, 128);
  ASSERT_EQ(base.depth, 128);
  const auto [bmin, bmax] = std::minmax_element(base.texels.begin(), base.texels.end());
  std::printf("cloud_base_noise in [%.4f, %.4f]\n", *bmin, *bmax);
  EXPECT_GE(*bmin, 0.0f);
  EXPECT_LE(*bmax, 1.0f);
  // B = saturate(remap(pw, lf - 1, 1, 0, 1)) >= (1 - lf) / (2 - lf): the contract's base shape
  // lies in about [0.5, 1] (measured [0.536, 0.914] for seed 7); coverage remaps it.
  EXPECT_GT(*bmax - *bmin, 0.2f);
  const sky::testing::VolumeImage weather = sky::testing::readCloudVolume(r, "cloud_weather");
  for (size_t i = 0; i < weather.texels.size(); ++i) {
    if (i % 4 == 3) {
      ASSERT_EQ(weather.texels[i], 0.0f);
    } else {
      ASSERT_TRUE(weather.texels[i] >= 0.0f && weather.texels[i] <= 1.0f) << i;
    }
  }
  const sky::testing::VolumeImage curl = sky::testing::readCloudVolume(r, "cloud_curl_noise");
  for (float v : curl.texels) ASSERT_TRUE(std::isfinite(v));

  // Texels against the formulas (16F: relative 2^-11, plus float evaluation).
  const uint32_t seed = 7;
  for (const auto& [i, j] : {std::pair{0, 0}, std::pair{17, 300}, std::pair{511, 42}}) {
    const double x = (i + 0.5) / 512, y = (j + 0.5) / 512;
    const double want = std::clamp(0.5 + 0.5 * pfbm(6 * x, 6 * y, 0.5, 6, 4, seed, kCov), 0.0, 1.0);
    EXPECT_NEAR(weather.at(i, j, 0, 0), want, want * std::ldexp(1.0, -11) + 1e-5) << "weather r at " << i << "," << j;
  }
  const sky::testing::VolumeImage detail = sky::testing::readCloudVolume(r, "cloud_detail_noise");
  for (const auto& [i, j, k] : {std::array{0, 0, 0}, std::array{5, 17, 31}, std::array{31, 2, 9}}) {
    const double x = (i + 0.5) / 32, y = (j + 0.5) / 32, z = (k + 0.5) / 32;
    const double want = 0.625 * wfbm(x, y, z, 2, seed, kWorley) + 0.25 * wfbm(x, y, z, 4, seed, kWorley) +
                        0.125 * wfbm(x, y, z, 8, seed, kWorley);
    EXPECT_NEAR(detail.at(i, j, k, 0), want, want * std::ldexp(1.0, -11) + 1e-5) << "detail at " << i << "," << j << "," << k;
  }

  // A new seed rebuilds both.
  r.setScene(noiseScene(8));
  EXPECT_TRUE(r.plan().has("cloud_noise"));
  EXPECT_TRUE(r.plan().has("cloud_weather"));
}

TEST_F(CloudNoiseTest, PlansOverTheLlvmpipeLoopCapAreRefusedNamingTheKnob) {
  if (glContext().info().renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "no loop cap";
  Renderer r(glContext());
  Scene s = noiseScene(0);
  s.clouds.quality.steps = 1024;
  s.clouds.quality.light_steps = 64;
  try {
    r.setScene(s);
    FAIL() << "expected a refusal";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clouds.quality.steps"), std::string::npos) << e.what();
  }
  // At test settings the march is far below it.
  r.setScene(noiseScene(0));
  for (const PlannedPass& p : r.plan().passes) EXPECT_LE(p.loop_iterations, 65535) << p.name;
}

TEST(CloudPlanTest, ListsTheCloudPassesWithTheirCostsBeforeTheComposite) {
  Scene s = noiseScene(0);
  s.clouds.quality.steps = 40;
  s.clouds.quality.light_steps = 5;
  const FramePlan plan = planFrame(s, {});
  std::vector<std::string> names;
  for (const PlannedPass& p : plan.passes) names.push_back(p.name);
  const auto at = [&](const std::string& n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  ASSERT_TRUE(plan.has("cloud_noise") && plan.has("cloud_weather") && plan.has("cloud_march"));
  EXPECT_LT(at("irradiance_lut"), at("cloud_march"));
  EXPECT_LT(at("cloud_noise"), at("cloud_march"));
  EXPECT_LT(at("cloud_weather"), at("cloud_march"));
  EXPECT_LT(at("cloud_march"), at("sky"));
  for (const PlannedPass& p : plan.passes) {
    if (p.name == "cloud_march") {
      EXPECT_EQ(p.stage, "fragment");
      // (steps + step-backs) view samples, each with light_steps sun samples at most.
      EXPECT_EQ(p.samples_per_pixel, (40 + kCloudMarchStepBacks) * (1 + 5));
      EXPECT_GT(p.loop_iterations, p.samples_per_pixel / 6);
      EXPECT_LE(p.loop_iterations, 65535);
    }
    if (p.name == "sky") {
      EXPECT_NE(std::find(p.defines.begin(), p.defines.end(), std::pair<std::string, std::string>{"SKY_CLOUDS", "1"}),
                p.defines.end());
    }
  }
  s.clouds.quality.pass = CloudPass::Compute;
  const FramePlan compute = planFrame(s, {});
  for (const PlannedPass& p : compute.passes) {
    if (p.name == "cloud_march") {
      EXPECT_EQ(p.stage, "compute");
    }
  }
  // The shadow map comes before the march, which then reads it.
  s.clouds.quality.shadow_map = true;
  const FramePlan shadowed = planFrame(s, {});
  std::vector<std::string> order;
  for (const PlannedPass& p : shadowed.passes) order.push_back(p.name);
  const auto sm = std::find(order.begin(), order.end(), "cloud_shadow_map");
  ASSERT_NE(sm, order.end());
  EXPECT_LT(sm, std::find(order.begin(), order.end(), "cloud_march"));
  s.clouds.quality.shadow_map = false;
  s.clouds.enabled = false;
  for (const PlannedPass& p : planFrame(s, {}).passes) EXPECT_EQ(p.name.rfind("cloud", 0), std::string::npos);
}

}  // namespace
}  // namespace sky::test
