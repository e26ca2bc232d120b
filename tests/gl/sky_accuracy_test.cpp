// The LUT sky against the converged all-orders CPU reference, in physical units, over a grid of
// directions: equirect captures (sky-render's mapping) at camera altitudes 0, 1 and 10 km and sun
// zeniths 0-80 deg. Directions: 36 rows (zenith 2.5..177.5 deg, ground included) x 9 columns
// (azimuth 10..170 deg from the sun; the sky is symmetric about the sun's vertical plane).
// Target (issue 4): median relative error <= 1%, 95th percentile <= 3%, max <= 6%, all three
// channels, away from the sun disc (no grid direction is within 2.5 deg of it).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "reference_queries.h"
#include "sky/renderer.h"

namespace sky::test {
namespace {

class SkyAccuracyTest : public GlTest {};

constexpr int kW = kAccuracyW, kH = kAccuracyH, kColumns = kAccuracyColumns;

struct Stats {
  double median = 0, p95 = 0, max = 0, mean_signed = 0;
};

Stats summarize(std::vector<double> rel, const std::vector<double>& signed_rel) {
  std::sort(rel.begin(), rel.end());
  Stats s;
  s.median = rel[rel.size() / 2];
  s.p95 = rel[static_cast<size_t>(0.95 * static_cast<double>(rel.size() - 1))];
  s.max = rel.back();
  for (double v : signed_rel) s.mean_signed += v / static_cast<double>(signed_rel.size());
  return s;
}

// Relative errors of one model over the whole grid; prints a line per case.
Stats measure(MultipleScatteringModel model, const std::vector<std::vector<double>>& ref) {
  Renderer renderer(glContext());
  std::vector<double> all, all_signed;
  size_t qi = 0;
  for (double alt : kAccuracyAltitudes) {
    for (double sun : kAccuracySunZeniths) {
      Scene s = equirectScene(kW, kH, alt, sun);
      s.sky.multiple_scattering = model;
      renderer.setScene(s);
      renderer.renderFrame();
      const Image img = renderer.readRadiance();
      std::vector<double> rel, signed_rel;
      for (int j = 0; j < kH; ++j) {
        for (int i = 0; i < kColumns; ++i, ++qi) {
          for (int c = 0; c < 3; ++c) {
            const double want = ref[qi][static_cast<size_t>(c)];
            const double got = img.at(i, j, c);
            EXPECT_TRUE(std::isfinite(got) && got >= 0.0);
            signed_rel.push_back((got - want) / want);
            rel.push_back(std::abs(got - want) / want);
          }
        }
      }
      const Stats st = summarize(rel, signed_rel);
      std::printf("  %-11s camera %5.0f m, sun zenith %2.0f: median %5.2f%%  p95 %5.2f%%  max %5.2f%%  mean %+5.2f%%\n",
                  multipleScatteringName(model).c_str(), alt, sun, 100 * st.median, 100 * st.p95, 100 * st.max,
                  100 * st.mean_signed);
      all.insert(all.end(), rel.begin(), rel.end());
      all_signed.insert(all_signed.end(), signed_rel.begin(), signed_rel.end());
    }
  }
  const Stats st = summarize(all, all_signed);
  std::printf("%-11s all cases: median %.2f%%  p95 %.2f%%  max %.2f%%  mean signed %+.2f%%\n",
              multipleScatteringName(model).c_str(), 100 * st.median, 100 * st.p95, 100 * st.max,
              100 * st.mean_signed);
  return st;
}

TEST_F(SkyAccuracyTest, LutSkyAgainstAllOrdersReference) {
  const std::vector<ReferenceQuery> queries = accuracyQueries();
  const auto ref = referenceRadiance(loadChannelAtmosphere("earth", ""), queries, "sky-accuracy-earth");
  const Stats hillaire = measure(MultipleScatteringModel::Hillaire, ref);
  const Stats directional = measure(MultipleScatteringModel::Directional, ref);
  EXPECT_LE(directional.median, 0.01);
  EXPECT_LE(directional.p95, 0.03);
  EXPECT_LE(directional.max, 0.06);
  // The directional model exists because Hillaire's isotropic one misses the target.
  EXPECT_LT(directional.median, hillaire.median);
  EXPECT_LT(directional.p95, hillaire.p95);
}

}  // namespace
}  // namespace sky::test
