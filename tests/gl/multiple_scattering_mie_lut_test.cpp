// multiple_scattering_mie_lut (directional model): the table of the Mie component's source J_M over
// view directions (shaders/atmosphere/ms_directions.glsl, baked per azimuthal Fourier mode by
// directional_ms_lut.comp with the kernels of directional_ms_mie_kernel.comp) against the same
// field's SH in multiple_scattering_lut. By Funk-Hecke the table's SH coefficients must be the
// field's times the phase's Legendre moments, j_k = lambda_l(k) c_k: l = 0 checks the kernels'
// normalisation (energy), l = 1..3 the azimuthal modes m = 1..3, the cosine rows and the layer
// order. Both come from one marched field, so what is left is the table's quadrature of J_M on its
// 24 x 16 directions and the bake's point quadrature in cos(theta) of the phase's lobe: measured,
// with headroom. Day and twilight texels (c_0 above 1e-4 of the largest), per channel: the
// relative L2 error of the 10-vector, |j - lambda c| / |lambda c|. Also: an atmosphere whose
// phases are all Rayleigh or uniform keeps no table (nothing to tabulate), nor does a quality with
// multiple_scattering_mie_table off.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "contract/contract.h"
#include "gl_test_env.h"
#include "lut_reference_cache.h"
#include "sky/model/lut_mapping.h"
#include "sky/model/resources.h"
#include "sky/renderer.h"
#include "sky/testing.h"

namespace sky::test {
namespace {

class MultipleScatteringMieLutTest : public GlTest {};

// Measured 2026-12-25 (test quality, 8 x 8 texels, 104 day and twilight texel-channels; EGL and
// OSMesa the same): degree <= 3 median 0.27%, p95 0.60%, max 0.64%; energy max 0.10%. Bounds:
// measured x 1.25. With the modes m >= 1 weighted as m = 0 in the bake's cosine series (a
// factor 2 off) the degree <= 3 median is 7.5% and the p95 40%.
constexpr double kMeasuredMedian = 2.70e-3, kMeasuredP95 = 5.97e-3, kMeasuredEnergyMax = 1.03e-3;

// The table's direction rows and columns, as ms_directions.glsl places them.
double tableCosine(int i, double mu_h) {
  const int half = contract::MIE_TABLE_COS / 2;
  if (i < half) return mu_h - (1.0 + mu_h) * (half - 1 - i) / (half - 1.0);
  return mu_h + (1.0 - mu_h) * (i - half) / (half - 1.0);
}

TEST_F(MultipleScatteringMieLutTest, TableIsTheFieldsFunkHeckeImageForTheMieComponent) {
  const LutTestSpec spec = lutTestSpec();
  Scene scene;
  scene.width = scene.height = 4;
  scene.sky.multiple_scattering = MultipleScatteringModel::Directional;
  scene.sky.quality = spec.gpu;
  Renderer renderer(glContext());
  renderer.setScene(scene);
  renderer.renderFrame();
  const int n = spec.gpu.multiple_scattering_size, layers = contract::MIE_TABLE_LAYERS;
  const std::vector<float> sh = decodeShLut(
      readLutTexture(sky::testing::lutTexture(renderer, "multiple_scattering_lut"), n, n, 10), n, n, 10);
  const std::vector<float> table = readLutTexture(sky::testing::lutTexture(renderer, "multiple_scattering_mie_lut"), n, n, layers);
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const contract::AtmosphereBlock block = toAtmosphereBlock(atm);
  ASSERT_GE(block.mie_table_component, 0);
  const contract::vec4 lambda = block.components[block.mie_table_component].phase_moments;
  const double Rg = atm.bottom_radius_m, Rt = atm.top_radius_m;
  const auto at = [n](const std::vector<float>& px, int layer, int x, int y, int c) {
    return static_cast<double>(px[((static_cast<size_t>(layer) * n + y) * n + x) * 4 + c]);
  };
  double c0_max = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) c0_max = std::max(c0_max, at(sh, 0, x, y, c));
  std::vector<double> rel, rel_energy;
  const int rows = contract::MIE_TABLE_COS, cols = contract::MIE_TABLE_PHI, half = rows / 2;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double h = model::lut::multipleScatteringHMuSFromUv(Rg, Rt, {(x + 0.5) / n, (y + 0.5) / n}, {n, n}).x;
      const double r = Rg + h, mu_h = -std::sqrt(std::max((r - Rg) * (r + Rg), 0.0)) / r;
      for (int c = 0; c < 3; ++c) {
        if (at(sh, 0, x, y, c) < 1e-4 * c0_max) continue;
        // j_k = int J Y_k: trapezoid over each half's equally spaced cosines and over phi on
        // [0, pi] (ends included), doubled for the mirrored half circle.
        double j[10] = {};
        for (int i = 0; i < rows; ++i) {
          const double span = i < half ? 1.0 + mu_h : 1.0 - mu_h;
          const int in_half = i < half ? i : i - half;
          const double w_cos = span / (half - 1.0) * (in_half == 0 || in_half == half - 1 ? 0.5 : 1.0);
          const double mu = tableCosine(i, mu_h), s2 = std::max(1.0 - mu * mu, 0.0);
          for (int jj = 0; jj < cols; ++jj) {
            const double phi = M_PI * jj / (cols - 1.0);
            const double w_phi = M_PI / (cols - 1.0) * (jj == 0 || jj == cols - 1 ? 0.5 : 1.0);
            const double J = std::exp(at(table, i * cols + jj, x, y, c));
            ASSERT_TRUE(std::isfinite(J)) << "texel " << x << "," << y << " layer " << i * cols + jj;
            for (int k = 0; k < 10; ++k) j[k] += 2.0 * w_cos * w_phi * J * model::lut::shBasis(k, mu, std::sqrt(s2) * std::cos(phi), s2);
          }
        }
        double err2 = 0, norm2 = 0;
        for (int k = 0; k < 10; ++k) {
          const double want = lambda[static_cast<size_t>(model::lut::shBand(k))] * at(sh, k, x, y, c);
          err2 += (j[k] - want) * (j[k] - want);
          norm2 += want * want;
        }
        rel.push_back(std::sqrt(err2 / norm2));
        rel_energy.push_back(std::abs(j[0] / (lambda[0] * at(sh, 0, x, y, c)) - 1.0));
      }
    }
  }
  std::printf("multiple_scattering_mie_lut %dx%d x %d directions (%s quality)\n", n, n, layers,
              spec.default_quality ? "default" : "test");
  const ErrorStats s = summarizeErrors(rel), e = summarizeErrors(rel_energy);
  printErrors("  |j - lambda c| / |lambda c| (degree <= 3)", s);
  printErrors("  |j_0 / (lambda_0 c_0) - 1| (energy)", e);
  EXPECT_GE(s.count, static_cast<size_t>(n * n * 3 / 2));
  EXPECT_LT(s.median, 1.25 * kMeasuredMedian);
  EXPECT_LT(s.p95, 1.25 * kMeasuredP95);
  EXPECT_LT(e.max, 1.25 * kMeasuredEnergyMax);
}

TEST_F(MultipleScatteringMieLutTest, LeftOutWhenNoPhaseIsForwardPeaked) {
  nlohmann::json j = nlohmann::json::parse(model::readPresetText("earth"));
  nlohmann::json kept = nlohmann::json::array();
  for (const auto& c : j["components"]) {
    if (c["name"] != "mie") kept.push_back(c);
  }
  j["components"] = kept;
  j["name"] = "earth-without-aerosol";
  const std::string path = ::testing::TempDir() + "earth_without_aerosol.json";
  std::ofstream(path) << j.dump();
  Scene scene;
  scene.width = scene.height = 4;
  scene.atmosphere.file = path;
  Renderer renderer(glContext());
  renderer.setScene(scene);
  renderer.renderFrame();
  bool has_ms = false;
  for (const std::string& t : sky::testing::allocatedTextures(renderer)) {
    EXPECT_NE(t, "multiple_scattering_mie_lut");
    has_ms = has_ms || t == "multiple_scattering_lut";
  }
  EXPECT_TRUE(has_ms);
  const Image img = renderer.readRadiance();
  for (float v : img.pixels) EXPECT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST_F(MultipleScatteringMieLutTest, LeftOutWhereTheQualityTurnsItOff) {
  // `low` turns it off (it would double that level's multiple-scattering rebuild); the earth's
  // aerosol then takes the SH like every other component.
  Scene scene;
  scene.width = scene.height = 4;
  scene.sky.quality = atmosphereQualityLevel("low");
  ASSERT_FALSE(scene.sky.quality.multiple_scattering_mie_table);
  Renderer renderer(glContext());
  renderer.setScene(scene);
  renderer.renderFrame();
  for (const std::string& t : sky::testing::allocatedTextures(renderer)) EXPECT_NE(t, "multiple_scattering_mie_lut");
  scene.sky.quality.multiple_scattering_mie_table = true;
  renderer.setScene(scene);
  renderer.renderFrame();
  bool has_table = false;
  for (const std::string& t : sky::testing::allocatedTextures(renderer)) has_table = has_table || t == "multiple_scattering_mie_lut";
  EXPECT_TRUE(has_table);
  const Image img = renderer.readRadiance();
  for (float v : img.pixels) EXPECT_TRUE(std::isfinite(v) && v >= 0.0f);
}

}  // namespace
}  // namespace sky::test
