// The multiple-scattering / irradiance LUT map of sky/model/lut_mapping.glsl (in double): it
// inverts itself, is monotonic in mu_s, and puts a texel centre exactly on the point's horizon
// for every width (the map's kink; docs/luts.md says why that matters); its altitude axis is the
// sqrt map. The sky-view map inverts itself and folds the azimuth about the sun's vertical plane.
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

// The sky-view map's columns: the azimuth from the sun folded to |phi| in [0, pi] (the sky is
// mirror-symmetric about the sun's vertical plane), texel-centred, so phi = 0 and pi land on the
// first and last texel centres; phi, -phi and phi + 2 pi k address the same texel; texel centres
// map back to themselves (but row H / 2, the ground's limit at the horizon: its zenith angle is the
// horizon's, and a view exactly there is a sky view, row H / 2 - 1).
TEST(LutMapping, SkyViewAzimuthFoldsAboutTheSunsPlaneAndInverts) {
  constexpr double kPi = 3.14159265358979;
  for (double w : {4.0, 48.0, 96.0, 97.0}) {
    const vec2 size(w, 180);
    const double r = kRg + 1000.0;
    EXPECT_NEAR(skyViewUvFromZenithAzimuth(kRg, r, 1.0, 0.0, size).x * w, 0.5, 1e-9) << w;
    EXPECT_NEAR(skyViewUvFromZenithAzimuth(kRg, r, 1.0, kPi, size).x * w, w - 0.5, 1e-9) << w;
    for (double phi : {0.1, 1.0, 2.5, 3.1}) {
      const double u = skyViewUvFromZenithAzimuth(kRg, r, 1.0, phi, size).x;
      for (double other : {-phi, phi + 2 * kPi, -phi - 4 * kPi, 2 * kPi - phi})
        EXPECT_NEAR(skyViewUvFromZenithAzimuth(kRg, r, 1.0, other, size).x, u, 1e-9) << w << " " << phi << " " << other;
    }
    for (int x = 0; x < w; ++x)
      for (int y : {0, 45, 89, 91, 179}) {
        const vec2 uv((x + 0.5) / w, (y + 0.5) / 180.0);
        const vec2 tp = skyViewZenithAzimuthFromUv(kRg, r, uv, size);
        EXPECT_GE(tp.y, 0.0);
        EXPECT_LE(tp.y, kPi);
        const vec2 back = skyViewUvFromZenithAzimuth(kRg, r, tp.x, tp.y, size);
        EXPECT_NEAR(back.x, uv.x, 1e-9) << w << " " << x << " " << y;
        EXPECT_NEAR(back.y, uv.y, 1e-9) << w << " " << x << " " << y;
      }
  }
}

}  // namespace
}  // namespace sky::model::lut
