// The engine's image in colour against the full spectrum (issue 11, part 3): the LUT sky's
// radiance converted the way the engine converts its frame (the matrix at the frame's sun zenith
// and camera altitude, which TonemapTest shows the tone mapping applies) against the colour
// reference's 48-wavelength CIE 1931 XYZ at the same directions (tests/data/sky_colour_reference.csv,
// set "eval": the pixel centres of a 16 x 17 equirect image, azimuths 11.25-168.75 deg x zeniths
// 5.3-111.2 deg, sky, the horizon row at exactly 90 deg and two ground rows; sun zenith 0 / 30 /
// 60 / 80 / 90 / 96, camera 0 / 1 / 10 km; set "altitude": the same from 4 and 30 km, between the
// conversion's fitted altitudes, reported and gated apart). Luminance error and CIEDE2000 in CIELAB relative to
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

std::vector<model::ColourSample> evalAndAltitudeSky() {
  std::ifstream in(SKY_COLOUR_REFERENCE);
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<model::ColourSample> out;
  for (const model::ColourSample& s : model::parseColourReference(ss.str(), SKY_COLOUR_REFERENCE))
    if ((s.set == "eval" || s.set == "altitude") && s.kind == "sky") out.push_back(s);
  return out;
}

TEST_F(ColourImageTest, LutSkyInColourAgainstTheFullSpectrumWithinMeasuredBounds) {
  const std::vector<model::ColourSample> ref = evalAndAltitudeSky();
  constexpr int kW = 16, kH = 17;
  Renderer r(glContext());
  std::vector<double> lum, de, lum_day, de_day;  // the eval scenes; their sun 0-80 deg
  std::vector<double> lum_between, de_between;   // the altitude set's scenes
  std::vector<double> horizon_lum;               // camera 0 m, view zenith exactly 90 deg
  size_t matched = 0;
  for (double sun : {0.0, 30.0, 60.0, 80.0, 90.0, 96.0}) {
    for (double alt : {0.0, 1000.0, 10000.0, 4000.0, 30000.0}) {
      const bool between = alt == 4000.0 || alt == 30000.0;
      Scene s = equirectScene(kW, kH, alt, sun);
      s.sky.sun_disc = false;
      r.setScene(s);
      r.renderFrame();
      const Image img = r.readRadiance();
      const model::ChannelMatrix m = model::channelMatrixAt(model::engineChannelToXyz(), sun, alt);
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
      if (between) {
        lum_between.insert(lum_between.end(), scene_lum.begin(), scene_lum.end());
        de_between.insert(de_between.end(), scene_de.begin(), scene_de.end());
        continue;
      }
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
  const model::Quantiles lb = model::quantiles(lum_between), db = model::quantiles(de_between);
  std::printf("  altitude set, 4 and 30 km: luminance median %.2f%%  p95 %.2f%%  max %.2f%%  CIEDE2000 median %.3f  "
              "p95 %.3f  max %.3f\n",
              100 * lb.median, 100 * lb.p95, 100 * lb.max, db.median, db.p95, db.max);
  // Measured 2026-12-25 (docs/atmosphere.md, "Colour"; EGL and OSMesa, identical digits; the
  // Mie table, the folded 96 x 144 sky-view LUT at 40 steps, the conversion fitted to CIEDE2000
  // per sun zenith and camera altitude on the fit set's 11 sun angles x 9 altitudes): luminance 0.15 / 1.48 /
  // 3.65%, CIEDE2000 0.253 / 0.863 / 2.655 (with the least-squares matrices per sun zenith on 6
  // angles: 0.08 / 0.99 / 4.26%, 0.259 / 1.511 / 4.630); bounds x 1.25. Every target (luminance
  // 1 / 3%, CIEDE2000 0.5 / 1.5 / 3) is met; where the margin would pass a figure over its target
  // (the CIEDE2000 max: 1.25 x 2.655 = 3.32) the target is the bound.
  constexpr double kMargin = 1.25;
  EXPECT_LE(l.median, kMargin * 0.0015);
  EXPECT_LE(l.p95, kMargin * 0.0148);
  EXPECT_LE(l.max, kMargin * 0.0365);
  EXPECT_LE(d.median, kMargin * 0.253);
  EXPECT_LE(d.p95, kMargin * 0.863);
  EXPECT_LE(d.max, std::min(3.0, kMargin * 2.655));
  // The altitude set, measured the same day: luminance 0.17 / 2.16 / 7.47%, CIEDE2000 0.235 /
  // 1.407 / 3.984 (the max at 30 km, sun 90; the luminance max at 30 km, sun 96: over the targets
  // set for 0-10 km, the conversion's own, docs/atmosphere.md "Colour"); bounds x 1.25.
  EXPECT_LE(lb.median, kMargin * 0.0017);
  EXPECT_LE(lb.p95, kMargin * 0.0216);
  EXPECT_LE(lb.max, kMargin * 0.0747);
  EXPECT_LE(db.median, kMargin * 0.235);
  EXPECT_LE(db.p95, kMargin * 1.407);
  EXPECT_LE(db.max, kMargin * 3.984);
}

}  // namespace
}  // namespace sky::test
