// transmittance_lut: the GPU LUT against the CPU reference bake at the same texels
// (lut_mapping.glsl compiled in both). The LUT holds the optical depth tau; T = exp(-tau) is
// compared. Target: 1e-3 relative wherever T > 1e-4.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl/gl.h"
#include "sky/renderer.h"
#include "sky/testing.h"
#include "gl_test_env.h"
#include "sky/model/lut_mapping.h"
#include "reference/transmittance_lut.h"

namespace sky::test {
namespace {

class TransmittanceLutTest : public GlTest {};

// The transmittance LUT's quality knobs (sky.quality.transmittance_*).
struct TransmittanceLutQuality {
  int width = 256, height = 64;
  int segments = 2;
};

std::vector<float> readRgba(GLuint texture, int w, int h) {
  std::vector<float> px(static_cast<size_t>(w) * h * 4);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * 4), px.data());
  return px;
}

struct Comparison {
  double max_rel = 0;
  int compared = 0;
};

Comparison compare(const std::string& preset, const TransmittanceLutQuality& q) {
  Scene scene;
  scene.atmosphere.preset = preset;
  scene.width = scene.height = 4;
  scene.sky.quality.transmittance_width = q.width;
  scene.sky.quality.transmittance_height = q.height;
  scene.sky.quality.transmittance_segments = q.segments;
  Renderer renderer(glContext());
  renderer.setScene(scene);
  EXPECT_TRUE(renderer.plan().has("transmittance_lut"));
  for (const PassTime& t : renderer.renderFrame()) {
    if (t.name == "transmittance_lut") {
      std::printf("%s: transmittance_lut %dx%d, %d segments: %.2f ms (first build, incl. compile)\n", preset.c_str(),
                  q.width, q.height, q.segments, t.cpu_ms);
    }
  }
  renderer.setScene(scene);
  EXPECT_TRUE(renderer.plan().has("transmittance_lut"));
  EXPECT_FALSE(passDue(renderer, "transmittance_lut")) << "unchanged inputs must not rebuild";
  const model::Atmosphere atm = loadChannelAtmosphere(preset, "");
  const std::vector<float> px = readRgba(sky::testing::lutTexture(renderer, "transmittance_lut"), q.width, q.height);
  const ref::LutImage ref_lut = ref::bakeTransmittanceLut(atm, q.width, q.height);
  Comparison out;
  for (int y = 0; y < q.height; ++y) {
    for (int x = 0; x < q.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const double want = ref_lut.at(x, y, c);
        // The LUT holds the optical depth (transmittance_lut.comp).
        const double tau = px[(static_cast<size_t>(y) * q.width + x) * 4 + c];
        EXPECT_TRUE(std::isfinite(tau) && tau >= 0.0);
        const double got = std::exp(-tau);
        if (want <= 1e-4) continue;
        out.max_rel = std::max(out.max_rel, std::abs(got - want) / want);
        ++out.compared;
      }
    }
  }
  return out;
}

TEST_F(TransmittanceLutTest, MatchesTheReferenceBakeTexelByTexel) {
  for (int segments : {1, 4}) {  // other settings, reported (2 is the default)
    for (const char* preset : {"earth", "clear-sky-2016"}) {
      const Comparison c = compare(preset, {256, 64, segments});
      std::printf("%s, %d segment(s): max relative error %.2e\n", preset, segments, c.max_rel);
    }
  }
  for (const char* preset : {"earth", "clear-sky-2016"}) {
    const Comparison c = compare(preset, {});
    std::printf("%s: %d texel channels with T > 1e-4, max relative error %.2e\n", preset, c.compared, c.max_rel);
    EXPECT_LT(c.max_rel, 1e-3) << preset;
    EXPECT_GT(c.compared, 256 * 64);
  }
}

TEST_F(TransmittanceLutTest, MappingRoundTripsAndHitsTheDomainEnds) {
  const double Rg = 6360e3, Rt = 6420e3;
  const model::lut::vec2 size(256, 64);
  for (double r : {Rg, Rg + 1.0, 6.39e6, Rt}) {
    const double mu_h = -std::sqrt(std::max(0.0, 1.0 - (Rg / r) * (Rg / r)));
    for (double mu : {mu_h, 0.5 * mu_h, 0.0, 0.3, 1.0}) {
      if (r == Rt && mu >= 0.0) continue;  // at the top every upward ray has d = 0: one texel column
      const model::lut::vec2 uv = model::lut::transmittanceUvFromRMu(Rg, Rt, r, mu, size);
      const model::lut::vec2 back = model::lut::transmittanceRMuFromUv(Rg, Rt, uv, size);
      EXPECT_NEAR(back.x, r, 1e-6 * r);
      EXPECT_NEAR(back.y, mu, 1e-6) << "r " << r << " mu " << mu;
    }
  }
  // Texel centres at the domain ends: the ground row and the top row, the horizon column and mu = 1.
  EXPECT_DOUBLE_EQ(model::lut::transmittanceUvFromRMu(Rg, Rt, Rg, 1.0, size).y, 0.5 / 64);
  EXPECT_DOUBLE_EQ(model::lut::transmittanceUvFromRMu(Rg, Rt, Rt, 1.0, size).y, 1.0 - 0.5 / 64);
  EXPECT_DOUBLE_EQ(model::lut::transmittanceUvFromRMu(Rg, Rt, Rg, 1.0, size).x, 0.5 / 256);
  EXPECT_NEAR(model::lut::transmittanceUvFromRMu(Rg, Rt, Rg, 0.0, size).x, 1.0 - 0.5 / 256, 1e-12);
}

}  // namespace
}  // namespace sky::test
