// tonemap: the displayed colour is the CPU's conversion of the radiance, for the frame's sun and
// camera altitude. The tone-mapped image must equal sRGB-encode(ACES(exposure * M L)) of the
// radiance image pixel by pixel, with M = radianceToLinearSrgb(sun zenith at the camera, camera
// altitude) (the matrices of luts/data/sky_colour_matrix.csv), and Renderer::radianceToLinearSrgb()
// must be that frame's M: the EXR's srgb channels and a host's own tone mapping use it.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "gl_test_env.h"
#include "sky/image.h"
#include "sky/lighting.h"

namespace sky::test {
namespace {

class TonemapTest : public GlTest {};

// The shader's curves (shaders/post/tonemap.frag): Narkowicz 2015's ACES fit and IEC 61966-2-1.
double acesFit(double x) { return std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
double srgbEncode(double c) { return c > 0.0031308 ? 1.055 * std::pow(c, 1.0 / 2.4) - 0.055 : 12.92 * c; }

TEST_F(TonemapTest, DisplayedColourIsTheSunDependentConversionOfTheRadiance) {
  Renderer r(glContext());
  glm::dmat3 noon{0.0};
  // Noon from the ground; dusk from 5 km, between the fitted altitudes (1 and 10 km).
  for (const auto& [sun_deg, altitude_m] : {std::pair{30.0, 0.0}, std::pair{93.0, 5000.0}}) {
    SCOPED_TRACE(sun_deg);
    Scene s;
    s.width = 48;
    s.height = 24;
    s.camera = {altitude_m, Projection::Equirect, 0.0, 0.0, 70.0};  // above the origin: its zenith is the world's
    s.sun.zenith_deg = sun_deg;
    s.exposure.ev100 = sun_deg < 90 ? 14.0 : 4.0;  // twilight is ~10^3 darker
    r.setScene(s, OutputRequest{true});
    r.renderFrame();
    const glm::dmat3 m = sky::radianceToLinearSrgb(sun_deg * std::numbers::pi / 180.0, altitude_m);
    const glm::dmat3 frame = r.radianceToLinearSrgb();
    // The frame's sun zenith comes back from its direction (acos of a dot product): rounding only.
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(frame[c][k], m[c][k], 1e-9 * std::abs(m[c][c]));
    if (sun_deg == 30.0) noon = m;
    const Image L = r.readRadiance(), shown = r.readTonemapped();
    ASSERT_EQ(L.width, shown.width);
    ASSERT_EQ(L.height, shown.height);
    const double exposure = 1.0 / (1.2 * std::exp2(s.exposure.ev100));
    double worst = 0;
    int lit = 0;
    for (int y = 0; y < L.height; ++y) {
      for (int x = 0; x < L.width; ++x) {
        const glm::dvec3 rgb = m * glm::dvec3(L.at(x, y, 0), L.at(x, y, 1), L.at(x, y, 2));
        for (int c = 0; c < 3; ++c) {
          const double want = srgbEncode(acesFit(std::max(rgb[c], 0.0) * exposure));
          worst = std::max(worst, std::abs(shown.at(x, y, c) - want));
          lit += want > 0.1;
        }
      }
    }
    // 8-bit storage (half a step) and float evaluation on the GPU.
    EXPECT_LE(worst, 0.6 / 255.0);
    EXPECT_GT(lit, L.width * L.height / 4) << "the exposure left the image dark: the test checks nothing";
  }
  // The conversion follows the sun (twilight's matrix is not noon's) and the camera's altitude.
  auto difference = [](const glm::dmat3& a, const glm::dmat3& b) {
    double d = 0;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[c][k] - b[c][k]) / std::abs(b[c][c]));
    return d;
  };
  const double dusk_rad = 93.0 * std::numbers::pi / 180.0;
  EXPECT_GT(difference(sky::radianceToLinearSrgb(dusk_rad, 0.0), noon), 0.01);
  EXPECT_GT(difference(sky::radianceToLinearSrgb(dusk_rad, 10000.0), sky::radianceToLinearSrgb(dusk_rad, 0.0)), 0.01);
}

}  // namespace
}  // namespace sky::test
