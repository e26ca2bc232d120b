// The LUT sky where it is hardest: twilight (sun 90-108 deg), a camera at 100 km (above the
// 60 km atmosphere: the per-pixel march serves it) and in orbit. Gated: finite, non-negative,
// no seam at the sky-view LUT's azimuth fold. Reported: the error against the all-orders reference
// (the twilight sky falls by orders of magnitude; relative error there is printed, not gated).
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

class SkyExtremesTest : public GlTest {};

constexpr int kW = kExtremesW, kH = kExtremesH;

Image capture(Renderer& r, const ExtremeCase& c, int w, int h) {
  r.setScene(equirectScene(w, h, c.altitude_m, c.sun_zenith_deg));
  r.renderFrame();
  return r.readRadiance();
}

TEST_F(SkyExtremesTest, TwilightAndHighCamerasAreFiniteAndReportTheirError) {
  const std::vector<ExtremeCase>& cases = kExtremeCases;
  const std::vector<ReferenceQuery> queries = extremesQueries();
  const auto ref = referenceRadiance(loadChannelAtmosphere("earth", ""), queries, "sky-extremes-earth");
  Renderer renderer(glContext());
  size_t qi = 0;
  for (const ExtremeCase& c : cases) {
    const Image img = capture(renderer, c, kW, kH);
    for (float v : img.pixels) {
      ASSERT_TRUE(std::isfinite(v)) << "camera " << c.altitude_m << " sun " << c.sun_zenith_deg;
      ASSERT_GE(v, 0.0f) << "camera " << c.altitude_m << " sun " << c.sun_zenith_deg;
    }
    std::vector<double> rel;
    double ref_max = 0;
    for (int j = 0; j < kH; ++j) {
      for (int i = 0; i < kW / 2; ++i, ++qi) {
        for (size_t ch = 0; ch < 3; ++ch) ref_max = std::max(ref_max, ref[qi][ch]);
      }
    }
    qi -= static_cast<size_t>(kH * (kW / 2));
    for (int j = 0; j < kH; ++j) {
      for (int i = 0; i < kW / 2; ++i, ++qi) {
        for (int ch = 0; ch < 3; ++ch) {
          const double want = ref[qi][static_cast<size_t>(ch)];
          // Relative error where the reference is above 1e-4 of this view's brightest direction
          // (below, in the Earth's shadow, radiance is ~0 and its relative error meaningless).
          if (want > 1e-4 * ref_max) rel.push_back(std::abs(img.at(i, j, ch) - want) / want);
        }
      }
    }
    std::sort(rel.begin(), rel.end());
    std::printf("camera %8.0f m, sun zenith %5.1f: %4zu values, median %6.2f%%  p95 %6.2f%%  max %6.2f%%\n",
                c.altitude_m, c.sun_zenith_deg, rel.size(), 100 * rel[rel.size() / 2],
                100 * rel[static_cast<size_t>(0.95 * static_cast<double>(rel.size() - 1))], 100 * rel.back());
  }
}

// The sky is symmetric about the sun's vertical plane, so the equirect columns either side of the
// sun's azimuth (column 0 at +half a pixel, the last at -half a pixel) must match: a seam where
// the sky-view LUT folds the azimuth (phi and -phi address the same texels) would break that.
TEST_F(SkyExtremesTest, NoSeamAtTheSkyViewAzimuthFold) {
  Renderer renderer(glContext());
  for (double sun : {30.0, 85.0, 100.0}) {
    const Image img = capture(renderer, {500, sun}, 128, 64);
    double worst = 0;
    for (int j = 0; j < img.height; ++j) {
      for (int ch = 0; ch < 3; ++ch) {
        const double a = img.at(0, j, ch), b = img.at(img.width - 1, j, ch);
        if (std::max(a, b) > 1e-12) worst = std::max(worst, std::abs(a - b) / std::max(a, b));
      }
    }
    std::printf("sun zenith %5.1f: wrap columns differ by at most %.2e relative\n", sun, worst);
    EXPECT_LT(worst, 2e-3) << "sun zenith " << sun;
  }
}

}  // namespace
}  // namespace sky::test
