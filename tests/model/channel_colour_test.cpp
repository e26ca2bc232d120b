// The engine's conversion of its three channel samples to colour, against the full spectrum:
// the colour reference (tests/data/sky_colour_reference.csv, `sky-ref colour`: all-orders sky
// radiance at 48 wavelengths converted through CIE 1931) and its channel samples at 680, 550,
// 440 nm from the same solve, so the figures are the conversion's error alone (no LUT error).
// Luminance error (Y_conv - Y_ref) / Y_ref and CIEDE2000 in CIELAB relative to the scene's
// exposure white (sky/model/channel_colour.h), median / p95 / max over the eval set: sun zenith
// 0/30/60/80/90/96, camera 0/1/10 km, 8 x 11 directions (sky, horizon, ground; the other half of the azimuths mirrors them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sky/model/channel_colour.h"
#include "sky/model/resources.h"

namespace sky::model {
namespace {

const std::vector<ColourSample>& reference() {
  static const std::vector<ColourSample> rows = [] {
    std::ifstream in(SKY_COLOUR_REFERENCE);
    std::stringstream ss;
    ss << in.rdbuf();
    return parseColourReference(ss.str(), SKY_COLOUR_REFERENCE);
  }();
  return rows;
}

std::vector<ColourSample> select(const std::string& set, const std::string& kind, double sun = -1, double alt = -1) {
  std::vector<ColourSample> out;
  for (const ColourSample& s : reference()) {
    if (s.set != set || s.kind != kind) continue;
    if (sun >= 0 && s.sun_zenith_deg != sun) continue;
    if (alt >= 0 && s.altitude_m != alt) continue;
    out.push_back(s);
  }
  return out;
}

void print(const char* name, const ConversionError& e) {
  std::printf("  %-34s n %4zu  luminance |err| median %5.2f%%  p95 %5.2f%%  max %6.2f%%  (mean %+6.2f%%)  "
              "CIEDE2000 median %5.2f  p95 %5.2f  max %5.2f\n",
              name, e.count, 100 * e.luminance.median, 100 * e.luminance.p95, 100 * e.luminance.max,
              100 * e.luminance_mean, e.ciede2000.median, e.ciede2000.p95, e.ciede2000.max);
}

constexpr double kEvalSuns[] = {0, 30, 60, 80, 90, 96};
constexpr double kCameras[] = {0, 1000, 10000};

TEST(ChannelColour, ReferenceCoversTheEvalViewsAndTheFitSetIsDisjoint) {
  std::set<double> fit_suns;
  for (const ColourSample& s : select("fit", "sky")) fit_suns.insert(s.sun_zenith_deg);
  for (double sun : kEvalSuns) {
    EXPECT_EQ(fit_suns.count(sun), 0u) << sun;
    for (double alt : kCameras) {
      EXPECT_EQ(select("eval", "sky", sun, alt).size(), 8u * 11u) << sun << " " << alt;
      EXPECT_EQ(select("eval", "white", sun, alt).size(), 1u) << sun << " " << alt;
    }
  }
  for (const ColourSample& s : reference()) {
    EXPECT_TRUE(std::isfinite(s.xyz.y) && s.xyz.y > 0) << s.sun_zenith_deg << " " << s.view_zenith_deg;
    for (double c : s.channels) EXPECT_TRUE(std::isfinite(c) && c > 0);
  }
}

TEST(ChannelColour, CompiledInMatricesAreThePerSunFitOfTheReference) {
  // luts/data/sky_colour_matrix.csv is written by `sky-ref colour --matrix`; refitting here from
  // the checked-in table must give the same numbers (17 digits; the fit is deterministic).
  const SunChannelMatrices fit = fitChannelToXyzPerSun(fitSamples(reference()));
  const SunChannelMatrices& m = engineChannelToXyz();
  ASSERT_EQ(m.sun_zenith_deg, fit.sun_zenith_deg);
  ASSERT_EQ(m.sun_zenith_deg, (std::vector<double>{15, 45, 70, 85, 93, 98}));  // the fit set's angles
  for (size_t k = 0; k < fit.matrix.size(); ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(m.matrix[k].m[r][c], fit.matrix[k].m[r][c], 1e-12 * std::abs(fit.matrix[k].m[r][c])) << k << r << c;
  // A matrix file that is not one is an error naming the file.
  const std::string head = "sun_zenith,row,L680,L550,L440\n";
  for (const std::string& bad : std::vector<std::string>{head + "15,X,1,2,3\n", head + "15,X,1,2,3\n15,Y,1,2,x\n15,Z,1,2,3\n",
                                head + "15,X,1,2,3\n16,Y,1,2,3\n15,Z,1,2,3\n",
                                head + "15,X,1,2,3\n15,Y,1,2,3\n15,Z,1,2,3\n15,X,1,2,3\n15,Y,1,2,3\n15,Z,1,2,3\n",
                                "row,L680,L550,L440\nX,1,2,3\nY,1,2,3\nZ,1,2,3\n", std::string("# only a comment\n")}) {
    EXPECT_THROW(
        {
          try {
            parseSunChannelMatrices(bad, "m.csv");
          } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("m.csv"), std::string::npos) << e.what();
            throw;
          }
        },
        std::runtime_error)
        << bad;
  }
  const SunChannelMatrices back = parseSunChannelMatrices(formatSunChannelMatrices(fit, "round trip"), "m.csv");
  ASSERT_EQ(back.sun_zenith_deg, fit.sun_zenith_deg);
  for (size_t k = 0; k < fit.matrix.size(); ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.matrix[k].m[r][c], fit.matrix[k].m[r][c]);
}

TEST(ChannelColour, MatrixIsLinearInTheSunZenithAndHeldBeyondTheFittedAngles) {
  const SunChannelMatrices& m = engineChannelToXyz();
  auto at = [&](double sun, int r, int c) { return channelMatrixAt(m, sun).m[r][c]; };
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      for (size_t k = 0; k < m.sun_zenith_deg.size(); ++k) EXPECT_EQ(at(m.sun_zenith_deg[k], r, c), m.matrix[k].m[r][c]);
      // A quarter of the way from 85 to 93 deg.
      EXPECT_NEAR(at(87.0, r, c), 0.75 * m.matrix[3].m[r][c] + 0.25 * m.matrix[4].m[r][c], 1e-12 * std::abs(m.matrix[3].m[r][c]));
      EXPECT_EQ(at(0.0, r, c), m.matrix.front().m[r][c]);
      EXPECT_EQ(at(180.0, r, c), m.matrix.back().m[r][c]);
    }
  }
}

// Gates: the measured figures on the eval set (docs/atmosphere.md, "Colour", 2026-12-18) with a
// 25% margin, for the engine's per-sun conversion and for the two it is measured against: the
// piecewise-linear reconstruction (the engine's first) and one fixed fitted matrix (its second).
// Each must stay the worse, or the per-sun fit has lost its reason.
struct Gate {
  double lum_median, lum_p95, lum_max, de_median, de_p95, de_max;
};
constexpr double kMargin = 1.25;
constexpr Gate kEngineMeasured = {0.00050, 0.0051, 0.0340, 0.25, 1.96, 4.70};  // 2026-12-18
constexpr Gate kFixedMeasured = {0.00827, 0.0170, 0.0673, 1.18, 4.31, 10.21};

void expectWithin(const ConversionError& e, const Gate& g) {
  EXPECT_LE(e.luminance.median, kMargin * g.lum_median);
  EXPECT_LE(e.luminance.p95, kMargin * g.lum_p95);
  EXPECT_LE(e.luminance.max, kMargin * g.lum_max);
  EXPECT_LE(e.ciede2000.median, kMargin * g.de_median);
  EXPECT_LE(e.ciede2000.p95, kMargin * g.de_p95);
  EXPECT_LE(e.ciede2000.max, kMargin * g.de_max);
}

TEST(ChannelColour, EngineConversionMeetsTheMeasuredColourErrorOnTheEvalSet) {
  const ChannelMatrix pl = piecewiseLinearChannelToXyz();
  const ChannelMatrix fixed = fitChannelToXyz(fitSamples(reference()));
  const SunChannelMatrices& engine = engineChannelToXyz();
  auto printAll = [&](const std::string& what, const std::vector<ColourSample>& v) {
    print((what + " piecewise linear").c_str(), conversionError(pl, v));
    print((what + " fixed fit").c_str(), conversionError(fixed, v));
    print((what + " per-sun fit").c_str(), conversionError(engine, v));
  };
  std::printf("eval set, sky and ground views, per sun zenith (all three cameras):\n");
  for (double sun : kEvalSuns) {
    char name[32];
    std::snprintf(name, sizeof name, "sun %2.0f", sun);
    printAll(name, select("eval", "sky", sun));
  }
  std::printf("per camera (all sun angles):\n");
  for (double alt : kCameras) {
    std::vector<ColourSample> v;
    for (double sun : kEvalSuns)
      for (const ColourSample& s : select("eval", "sky", sun, alt)) v.push_back(s);
    char name[32];
    std::snprintf(name, sizeof name, "camera %5.0f m", alt);
    printAll(name, v);
  }
  std::printf("single views from the ground (white: that scene's brightest eval sky view):\n");
  for (double sun : kEvalSuns) {
    double white = 0;
    for (const ColourSample& s : select("eval", "sky", sun, 0)) white = std::max(white, s.xyz.y);
    const ChannelMatrix per_sun = channelMatrixAt(engine, sun);
    for (const ColourSample& spot : select("spot", "sky", sun, 0)) {
      for (const auto& [name, m] : {std::pair{"piecewise linear", &pl}, std::pair{"fixed fit", &fixed},
                                    std::pair{"per-sun fit", &per_sun}}) {
        const ViewError e = viewError(*m, spot, white);
        std::printf("  sun %2.0f %-8s %-16s luminance %+6.2f%%  CIEDE2000 %5.2f\n", sun,
                    spot.view_zenith_deg == 0 ? "zenith" : "horizon", name, 100 * e.luminance, e.ciede2000);
      }
    }
  }
  const std::vector<ColourSample> all = select("eval", "sky");
  const ConversionError before = conversionError(pl, all), second = conversionError(fixed, all),
                        now = conversionError(engine, all);
  std::printf("all eval views:\n");
  print("piecewise linear", before);
  print("fixed fitted matrix", second);
  print("per-sun fitted matrices (engine)", now);
  printAll("white surface,", select("eval", "white"));
  print("fit set itself, per-sun fit", conversionError(engine, fitSamples(reference())));

  expectWithin(now, kEngineMeasured);
  expectWithin(second, kFixedMeasured);
  EXPECT_LT(now.ciede2000.p95, second.ciede2000.p95);
  EXPECT_LT(now.ciede2000.max, second.ciede2000.max);
  EXPECT_LT(second.ciede2000.p95, before.ciede2000.p95);
  EXPECT_LT(second.luminance.p95, before.luminance.p95);
}

}  // namespace
}  // namespace sky::model
