// The engine's image in colour against the full spectrum (issue 11, part 3): the LUT sky's
// radiance converted the way the engine converts its frame (the per-sun matrix at the frame's
// sun zenith, which TonemapTest shows the tone mapping applies) against the colour reference's
// 48-wavelength CIE 1931 XYZ at the same directions (tests/data/sky_colour_reference.csv, set
// "eval": the pixel centres of a 16 x 17 equirect image, azimuths 11.25-168.75 deg x zeniths
// 5.3-111.2 deg, sky, the horizon row at exactly 90 deg and two ground rows; sun zenith 0 / 30 /
// 60 / 80 / 90 / 96, camera 0 / 1 / 10 km). Luminance error and CIEDE2000 in CIELAB relative to
// each scene's exposure white, as sky/model/channel_colour.h defines them: this is the LUTs'
// error and the conversion's together (ChannelColour.* measures the conversion alone).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "gl_test_env.h"
#include "sky/model/channel_colour.h"

namespace sky::test {
namespace {

class ColourImageTest : public GlTest {};

std::vector<model::ColourSample> evalSky() {
  std::ifstream in(SKY_COLOUR_REFERENCE);
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<model::ColourSample> out;
  for (const model::ColourSample& s : model::parseColourReference(ss.str(), SKY_COLOUR_REFERENCE))
    if (s.set == "eval" && s.kind == "sky") out.push_back(s);
  return out;
}

TEST_F(ColourImageTest, LutSkyInColourAgainstTheFullSpectrumWithinMeasuredBounds) {
  const std::vector<model::ColourSample> ref = evalSky();
  constexpr int kW = 16, kH = 17;
  Renderer r(glContext());
  std::vector<double> lum, de, lum_day, de_day;  // all scenes; sun 0-80 deg
  std::vector<double> horizon_lum;               // camera 0 m, view zenith exactly 90 deg
  size_t matched = 0;
  for (double sun : {0.0, 30.0, 60.0, 80.0, 90.0, 96.0}) {
    for (double alt : {0.0, 1000.0, 10000.0}) {
      Scene s = equirectScene(kW, kH, alt, sun);
      s.sky.sun_disc = false;
      r.setScene(s);
      r.renderFrame();
      const Image img = r.readRadiance();
      const model::ChannelMatrix m = model::channelMatrixAt(model::engineChannelToXyz(), sun);
      double white = 0;
      for (const model::ColourSample& v : ref)
        if (v.sun_zenith_deg == sun && v.altitude_m == alt) white = std::max(white, v.xyz.y);
      std::vector<double> scene_lum, scene_de;
      for (const model::ColourSample& v : ref) {
        if (v.sun_zenith_deg != sun || v.altitude_m != alt) continue;
        // The pixel whose centre is the view: zenith (j + 0.5) 180 / kH, azimuth (i + 0.5) 360 / kW.
        const int i = static_cast<int>(std::lround(v.view_azimuth_deg * kW / 360.0 - 0.5));
        const int j = static_cast<int>(std::lround(v.view_zenith_deg * kH / 180.0 - 0.5));
        ASSERT_NEAR((j + 0.5) * 180.0 / kH, v.view_zenith_deg, 1e-3);
        ASSERT_NEAR((i + 0.5) * 360.0 / kW, v.view_azimuth_deg, 1e-3);
        model::ColourSample engine = v;
        for (int c = 0; c < 3; ++c) engine.channels[static_cast<size_t>(c)] = img.at(i, j, c);
        const model::ViewError e = model::viewError(m, engine, white);
        ++matched;
        if (alt == 0 && v.view_zenith_deg == 90.0) {
          // From the ground itself the radiance is discontinuous exactly at the horizon (the
          // grazing ray sees the long path, any ray below it the ground at the camera's feet),
          // and the float direction of the pixel centre falls on either side: reported, not pooled.
          horizon_lum.push_back(std::abs(e.luminance));
          continue;
        }
        scene_lum.push_back(std::abs(e.luminance));
        scene_de.push_back(e.ciede2000);
      }
      const model::Quantiles l = model::quantiles(scene_lum), d = model::quantiles(scene_de);
      std::printf("  sun %2.0f camera %5.0f m: luminance |err| median %6.2f%%  p95 %6.2f%%  max %6.2f%%  CIEDE2000 "
                  "median %5.2f  p95 %5.2f  max %5.2f\n",
                  sun, alt, 100 * l.median, 100 * l.p95, 100 * l.max, d.median, d.p95, d.max);
      lum.insert(lum.end(), scene_lum.begin(), scene_lum.end());
      de.insert(de.end(), scene_de.begin(), scene_de.end());
      if (sun <= 80) {
        lum_day.insert(lum_day.end(), scene_lum.begin(), scene_lum.end());
        de_day.insert(de_day.end(), scene_de.begin(), scene_de.end());
      }
    }
  }
  EXPECT_EQ(matched, ref.size());
  const model::Quantiles h = model::quantiles(horizon_lum);
  std::printf("  camera 0 m, view zenith exactly 90 (%zu views, not pooled): luminance |err| median %.1f%%  max %.1f%%\n",
              horizon_lum.size(), 100 * h.median, 100 * h.max);
  const model::Quantiles l = model::quantiles(lum), d = model::quantiles(de);
  const model::Quantiles ld = model::quantiles(lum_day), dd = model::quantiles(de_day);
  std::printf("  sun 0-96, all views (target luminance 1 / 3%%, CIEDE2000 0.5 / 1.5 / 3): luminance median %.2f%%  "
              "p95 %.2f%%  max %.2f%%  CIEDE2000 median %.3f  p95 %.3f  max %.3f\n",
              100 * l.median, 100 * l.p95, 100 * l.max, d.median, d.p95, d.max);
  std::printf("  sun 0-80: luminance median %.2f%%  p95 %.2f%%  max %.2f%%  CIEDE2000 median %.2f  p95 %.2f  max %.2f\n",
              100 * ld.median, 100 * ld.p95, 100 * ld.max, dd.median, dd.p95, dd.max);
  // Measured 2026-12-25 (docs/atmosphere.md, "Colour"; EGL and OSMesa, identical digits; the
  // Mie table, the folded 96 x 144 sky-view LUT at 40 steps, the colour table re-solved with the
  // reference's ground fix): luminance 0.08 / 0.99 / 4.26%, CIEDE2000 0.259 / 1.511 / 4.630
  // (192 x 108 at 30 steps: 0.10 / 0.99 / 4.48%, 0.259 / 1.499 / 4.582; with the Mie source from
  // the SH the luminance was 0.12 / 1.31 / 9.55%); bounds x 1.25. The luminance targets (1 / 3%)
  // and the CIEDE2000 median (0.5) are met; the CIEDE2000 p95 (1.5) is missed by 0.011 and the max
  // (3) is not met: the 3-channel conversion sets both (sun 96 from 10 km, printed above).
  constexpr double kMargin = 1.25;
  EXPECT_LE(l.median, kMargin * 0.0008);
  EXPECT_LE(l.p95, kMargin * 0.0099);
  EXPECT_LE(l.max, kMargin * 0.0426);
  EXPECT_LE(d.median, kMargin * 0.259);
  EXPECT_LE(d.p95, kMargin * 1.511);
  EXPECT_LE(d.max, kMargin * 4.630);
}

}  // namespace
}  // namespace sky::test
