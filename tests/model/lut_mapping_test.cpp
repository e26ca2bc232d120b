// The multiple-scattering / irradiance LUT map of sky/model/lut_mapping.glsl (in double): it
// inverts itself, is monotonic in mu_s, and puts a texel centre exactly on the point's horizon
// for every width (the map's kink; docs/luts.md says why that matters); its altitude axis is the
// sqrt map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sky/model/lut_mapping.h"

namespace sky::model::lut {
namespace {

constexpr double kRg = 6360e3, kRt = 6420e3;

TEST(LutMapping, MultipleScatteringMapInvertsAndIsMonotonic) {
  for (double n : {4.0, 8.0, 31.0, 32.0, 33.0, 64.0}) {
    for (double h : {0.0, 1.0, 1000.0, 30e3, 60e3}) {
      double prev = -2;
      for (int i = 0; i <= 400; ++i) {
        const double x = i / 400.0;
        const double mu_s = muSFromHUnit(kRg, h, x, n);
        EXPECT_GE(mu_s, prev) << "n " << n << " h " << h << " x " << x;
        prev = mu_s;
        EXPECT_NEAR(unitFromHMuS(kRg, h, mu_s, n), x, 1e-9) << "n " << n << " h " << h << " x " << x;
      }
    }
  }
}

// The altitude axis, y = sqrt(h / (Rt - Rg)) at texel centres: h -> uv -> h returns h, the first
// and last rows sit on the ground and the top, and a 32-row LUT has its first row above the ground
// at (Rt - Rg) / 31^2 (62 m for the earth), where the twilight field changes fastest.
TEST(LutMapping, AltitudeAxisIsSqrtAndCrowdsAtTheGround) {
  for (double n : {4.0, 16.0, 32.0, 64.0}) {
    for (double h : {0.0, 1.0, 62.0, 1000.0, 30e3, 60e3}) {
      const vec2 uv = multipleScatteringUvFromHMuS(kRg, kRt, h, 0.3, vec2(8, n));
      EXPECT_NEAR(multipleScatteringHMuSFromUv(kRg, kRt, uv, vec2(8, n)).x, h, 1e-6 * (kRt - kRg)) << n << " " << h;
    }
    const double first = multipleScatteringHMuSFromUv(kRg, kRt, vec2(0.5 / 8, 0.5 / n), vec2(8, n)).x;
    const double last = multipleScatteringHMuSFromUv(kRg, kRt, vec2(0.5 / 8, 1 - 0.5 / n), vec2(8, n)).x;
    EXPECT_NEAR(first, 0.0, 1e-9);
    EXPECT_NEAR(last, kRt - kRg, 1e-6);
  }
  const double second = multipleScatteringHMuSFromUv(kRg, kRt, vec2(0.5 / 8, 1.5 / 32), vec2(8, 32)).x;
  EXPECT_NEAR(second, (kRt - kRg) / (31.0 * 31.0), 1e-6);
}

TEST(LutMapping, HorizonFallsOnATexelCentreForEveryWidth) {
  for (int n : {4, 5, 8, 16, 32, 33, 64, 65, 128}) {
    for (double h : {0.0, 5000.0, 59e3}) {
      const double mu_h = lutHorizonMu(kRg, h);
      const vec2 uv = multipleScatteringUvFromHMuS(kRg, kRt, h, mu_h, vec2(n, 8));
      const double texel = uv.x * n - 0.5;  // texel index at the horizon
      EXPECT_NEAR(texel, std::round(texel), 1e-9) << "n " << n << " h " << h;
      // Both pieces keep texels: the shadow side and the lit side each get about half.
      EXPECT_GE(std::round(texel), n / 2 - 1.0);
      EXPECT_LE(std::round(texel), n / 2 + 0.0);
    }
  }
}

}  // namespace
}  // namespace sky::model::lut
