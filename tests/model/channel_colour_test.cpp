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
constexpr double kBetweenCameras[] = {4000, 30000};  // the "altitude" set: interpolated, held

TEST(ChannelColour, ReferenceCoversTheEvalViewsAndTheFitSetIsDisjoint) {
  std::set<double> fit_suns;
  for (const ColourSample& s : select("fit", "sky")) fit_suns.insert(s.sun_zenith_deg);
  for (double sun : kEvalSuns) {
    EXPECT_EQ(fit_suns.count(sun), 0u) << sun;
    for (double alt : kCameras) {
      EXPECT_EQ(select("eval", "sky", sun, alt).size(), 8u * 11u) << sun << " " << alt;
      EXPECT_EQ(select("eval", "white", sun, alt).size(), 1u) << sun << " " << alt;
    }
    for (double alt : kBetweenCameras) EXPECT_EQ(select("altitude", "sky", sun, alt).size(), 8u * 11u) << sun << " " << alt;
  }
  // The fit set is a grid: every fit sun angle from every fit camera, 9 x 9 directions; the eval
  // cameras are fit cameras, the altitude set's are not.
  std::set<double> fit_cameras;
  for (const ColourSample& s : select("fit", "sky")) fit_cameras.insert(s.altitude_m);
  for (double sun : fit_suns)
    for (double alt : fit_cameras) EXPECT_EQ(select("fit", "sky", sun, alt).size(), 81u) << sun << " " << alt;
  for (double alt : kCameras) EXPECT_EQ(fit_cameras.count(alt), 1u) << alt;
  for (double alt : kBetweenCameras) EXPECT_EQ(fit_cameras.count(alt), 0u) << alt;
  for (const ColourSample& s : reference()) {
    EXPECT_TRUE(std::isfinite(s.xyz.y) && s.xyz.y > 0) << s.sun_zenith_deg << " " << s.view_zenith_deg;
    for (double c : s.channels) EXPECT_TRUE(std::isfinite(c) && c > 0);
  }
}

TEST(ChannelColour, CompiledInMatricesAreTheCiede2000FitOfTheReference) {
  // luts/data/sky_colour_matrix.csv is written by `sky-ref colour --matrix`
  // (fitChannelMatrixTable). Here: its grid is the fit set's, refitting a few of its scenes from
  // the checked-in table gives the same numbers (17 digits; the fit is deterministic; all 99 take
  // 10 s, `sky-ref colour --table` does them), and every one is a minimum of its scene's RMS
  // CIEDE2000 below the least-squares matrix it starts from: no entry moved by 1e-4 of its row's
  // scale lowers the norm.
  const std::vector<ColourSample> fit_set = fitSamples(reference());
  const ChannelMatrixTable& m = engineChannelToXyz();
  ASSERT_EQ(m.altitude_m, (std::vector<double>{0, 1000, 2000, 3000, 5000, 7000, 10000, 20000, 50000}));
  // The fit set's angles: dense through twilight, where the right matrix changes fastest.
  ASSERT_EQ(m.sun_zenith_deg, (std::vector<double>{15, 45, 70, 82.5, 85, 87.5, 91.5, 93, 95, 97, 98}));
  auto sceneOf = [&](size_t a, size_t z) {
    std::vector<ColourSample> scene;
    for (const ColourSample& s : fit_set)
      if (s.altitude_m == m.altitude_m[a] && s.sun_zenith_deg == m.sun_zenith_deg[z]) scene.push_back(s);
    return scene;
  };
  for (const auto& [a, z] : {std::pair<size_t, size_t>{0, 0}, {1, 7}, {4, 9}, {6, 10}, {8, 5}}) {
    const ChannelMatrix refit = fitChannelToCiede2000(sceneOf(a, z), kEngineCiede2000Norm);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(m.at(a, z).m[r][c], refit.m[r][c], 1e-12 * std::abs(refit.m[r][c])) << a << " " << z << r << c;
  }
  for (size_t a = 0; a < m.altitude_m.size(); ++a) {
    for (size_t z = 0; z < m.sun_zenith_deg.size(); ++z) {
      SCOPED_TRACE(std::to_string(m.altitude_m[a]) + " m, sun " + std::to_string(m.sun_zenith_deg[z]));
      const std::vector<ColourSample> scene = sceneOf(a, z);
      ASSERT_EQ(scene.size(), 81u);
      const ChannelMatrix& best = m.at(a, z);
      const double norm = ciede2000Norm(best, scene, kEngineCiede2000Norm);
      EXPECT_LT(norm, ciede2000Norm(fitChannelToXyz(scene), scene, kEngineCiede2000Norm));
      for (int r = 0; r < 3; ++r) {
        const double scale = std::max({std::abs(best.m[r][0]), std::abs(best.m[r][1]), std::abs(best.m[r][2])});
        for (int c = 0; c < 3; ++c) {
          for (double step : {-1e-4, 1e-4}) {
            ChannelMatrix moved = best;
            moved.m[r][c] += step * scale;
            EXPECT_GE(ciede2000Norm(moved, scene, kEngineCiede2000Norm), norm * (1 - 1e-9)) << r << c << step;
          }
        }
      }
    }
  }
  // A matrix file that is not one is an error naming the file.
  const std::string head = "altitude,sun_zenith,row,L680,L550,L440\n";
  auto matrix = [](const std::string& alt, const std::string& sun) {
    return alt + "," + sun + ",X,1,2,3\n" + alt + "," + sun + ",Y,1,2,3\n" + alt + "," + sun + ",Z,1,2,3\n";
  };
  for (const std::string& bad : std::vector<std::string>{
           head + "0,15,X,1,2,3\n", head + "0,15,X,1,2,3\n0,15,Y,1,2,x\n0,15,Z,1,2,3\n",
           head + "0,15,X,1,2,3\n0,16,Y,1,2,3\n0,15,Z,1,2,3\n", head + matrix("0", "15") + matrix("0", "15"),
           head + matrix("0", "15") + matrix("0", "30") + matrix("10", "15"),  // not a grid
           head + matrix("10", "15") + matrix("0", "15"),                      // altitudes descending
           "sun_zenith,row,L680,L550,L440\n15,X,1,2,3\n15,Y,1,2,3\n15,Z,1,2,3\n", std::string("# only a comment\n")}) {
    EXPECT_THROW(
        {
          try {
            parseChannelMatrixTable(bad, "m.csv");
          } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find("m.csv"), std::string::npos) << e.what();
            throw;
          }
        },
        std::runtime_error)
        << bad;
  }
  const ChannelMatrixTable back = parseChannelMatrixTable(formatChannelMatrixTable(m, "round trip"), "m.csv");
  ASSERT_EQ(back.altitude_m, m.altitude_m);
  ASSERT_EQ(back.sun_zenith_deg, m.sun_zenith_deg);
  for (size_t k = 0; k < m.matrix.size(); ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.matrix[k].m[r][c], m.matrix[k].m[r][c]);
}

TEST(ChannelColour, FitRefusesAFitSetThatIsNotAGrid) {
  // One scene missing (1 km, sun 45), or one altitude with other sun angles: no table to
  // interpolate, an error rather than matrices at the wrong angles.
  std::vector<ColourSample> holed, shifted;
  for (const ColourSample& s : fitSamples(reference())) {
    if (s.altitude_m != 1000 || s.sun_zenith_deg != 45) holed.push_back(s);
    ColourSample t = s;
    if (t.altitude_m == 1000 && t.sun_zenith_deg == 45) t.sun_zenith_deg = 46;
    shifted.push_back(t);
  }
  for (const auto* v : {&holed, &shifted})
    EXPECT_THROW(fitChannelMatrixTable(*v, ColourFitObjective::kRelativeXyzLeastSquares, true), std::runtime_error);
  EXPECT_NO_THROW(fitChannelMatrixTable(holed, ColourFitObjective::kRelativeXyzLeastSquares, false));
}

TEST(ChannelColour, MatrixIsBilinearInTheSunZenithAndAltitudeAndHeldBeyondTheFittedValues) {
  const ChannelMatrixTable& m = engineChannelToXyz();
  const size_t na = m.altitude_m.size(), nz = m.sun_zenith_deg.size();
  auto at = [&](double sun, double alt, int r, int c) { return channelMatrixAt(m, sun, alt).m[r][c]; };
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      for (size_t a = 0; a < na; ++a) {
        for (size_t k = 0; k < nz; ++k) EXPECT_EQ(at(m.sun_zenith_deg[k], m.altitude_m[a], r, c), m.at(a, k).m[r][c]);
        // A quarter of the way between consecutive sun angles, at a fitted altitude.
        for (size_t k = 0; k + 1 < nz; ++k) {
          const double sun = 0.75 * m.sun_zenith_deg[k] + 0.25 * m.sun_zenith_deg[k + 1];
          const double want = 0.75 * m.at(a, k).m[r][c] + 0.25 * m.at(a, k + 1).m[r][c];
          EXPECT_NEAR(at(sun, m.altitude_m[a], r, c), want, 1e-12 * std::abs(m.at(a, k).m[r][c])) << sun;
        }
        // Held beyond the sun angles.
        EXPECT_EQ(at(0.0, m.altitude_m[a], r, c), m.at(a, 0).m[r][c]);
        EXPECT_EQ(at(180.0, m.altitude_m[a], r, c), m.at(a, nz - 1).m[r][c]);
      }
      // A third of the way between consecutive altitudes, halfway between two sun angles: the
      // bilinear blend.
      const double sun = 0.5 * (m.sun_zenith_deg[4] + m.sun_zenith_deg[5]);
      for (size_t a = 0; a + 1 < na; ++a) {
        const double alt = (2.0 * m.altitude_m[a] + m.altitude_m[a + 1]) / 3.0;
        const double want = (2.0 / 3.0) * 0.5 * (m.at(a, 4).m[r][c] + m.at(a, 5).m[r][c]) +
                            (1.0 / 3.0) * 0.5 * (m.at(a + 1, 4).m[r][c] + m.at(a + 1, 5).m[r][c]);
        EXPECT_NEAR(at(sun, alt, r, c), want, 1e-12 * std::abs(want)) << alt;
      }
      // Held below the ground's and above the highest fitted altitude (orbit).
      EXPECT_EQ(at(m.sun_zenith_deg[2], -1.0, r, c), m.at(0, 2).m[r][c]);
      EXPECT_EQ(at(m.sun_zenith_deg[2], 3.6e7, r, c), m.at(na - 1, 2).m[r][c]);
    }
  }
}

// Gates: the measured figures on the eval set (docs/atmosphere.md, "Colour") with a 25% margin,
// for the engine's conversion and for the ones it is measured against: the piecewise-linear
// reconstruction (the engine's first), one fixed least-squares matrix (its second) and one
// least-squares matrix per sun zenith (its third). Each must stay the worse, or the engine's fit
// has lost its reason.
struct Gate {
  double lum_median, lum_p95, lum_max, de_median, de_p95, de_max;
};
constexpr double kMargin = 1.25;
// Measured 2026-12-25 on the table with the fit set of 11 sun angles x 9 camera altitudes.
constexpr Gate kEngineMeasured = {0.00164, 0.00987, 0.0342, 0.235, 0.970, 2.61};
// The altitude set (4 and 30 km) is not within the CIEDE2000 max of 3 (3.95 at 30 km,
// sun 90) nor is its luminance max (6.5% at 30 km, sun 96): a 3x3 matrix per scene cannot carry
// every high-altitude twilight spectrum (docs/atmosphere.md, "Colour").
constexpr Gate kAltitudeSetMeasured = {0.00176, 0.0183, 0.0655, 0.224, 1.33, 3.96};
constexpr Gate kFixedMeasured = {0.00852, 0.0184, 0.0715, 1.19, 5.71, 9.78};

void expectWithin(const ConversionError& e, const Gate& g) {
  EXPECT_LE(e.luminance.median, kMargin * g.lum_median);
  EXPECT_LE(e.luminance.p95, kMargin * g.lum_p95);
  EXPECT_LE(e.luminance.max, kMargin * g.lum_max);
  EXPECT_LE(e.ciede2000.median, kMargin * g.de_median);
  EXPECT_LE(e.ciede2000.p95, kMargin * g.de_p95);
  EXPECT_LE(e.ciede2000.max, kMargin * g.de_max);
}

TEST(ChannelColour, EngineConversionMeetsTheMeasuredColourErrorOnTheEvalSet) {
  const std::vector<ColourSample> fit_set = fitSamples(reference());
  const ChannelMatrix pl = piecewiseLinearChannelToXyz();
  const ChannelMatrix fixed = fitChannelToXyz(fit_set);
  const ChannelMatrixTable per_sun = fitChannelMatrixTable(fit_set, ColourFitObjective::kRelativeXyzLeastSquares, false);
  const ChannelMatrixTable& engine = engineChannelToXyz();
  auto printAll = [&](const std::string& what, const std::vector<ColourSample>& v) {
    print((what + " piecewise linear").c_str(), conversionError(pl, v));
    print((what + " fixed fit").c_str(), conversionError(fixed, v));
    print((what + " per-sun least sq.").c_str(), conversionError(per_sun, v));
    print((what + " engine").c_str(), conversionError(engine, v));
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
    const ChannelMatrix sun_lsq = channelMatrixAt(per_sun, sun, 0), now = channelMatrixAt(engine, sun, 0);
    for (const ColourSample& spot : select("spot", "sky", sun, 0)) {
      for (const auto& [name, m] : {std::pair{"piecewise linear", &pl}, std::pair{"fixed fit", &fixed},
                                    std::pair{"per-sun least sq.", &sun_lsq}, std::pair{"engine", &now}}) {
        const ViewError e = viewError(*m, spot, white);
        std::printf("  sun %2.0f %-8s %-17s luminance %+6.2f%%  CIEDE2000 %5.2f\n", sun,
                    spot.view_zenith_deg == 0 ? "zenith" : "horizon", name, 100 * e.luminance, e.ciede2000);
      }
    }
  }
  const std::vector<ColourSample> all = select("eval", "sky");
  const ConversionError before = conversionError(pl, all), second = conversionError(fixed, all),
                        third = conversionError(per_sun, all), now = conversionError(engine, all);
  std::printf("all eval views:\n");
  print("piecewise linear", before);
  print("fixed fitted matrix", second);
  print("per-sun least squares", third);
  print("engine (CIEDE2000, sun x altitude)", now);
  printAll("white surface,", select("eval", "white"));
  std::printf("the altitude set (eval views from 4 and 30 km: interpolated and held in altitude):\n");
  for (double alt : kBetweenCameras) {
    char name[32];
    std::snprintf(name, sizeof name, "camera %5.0f m", alt);
    printAll(name, select("altitude", "sky", -1, alt));
  }
  const ConversionError between = conversionError(engine, select("altitude", "sky"));
  print("altitude set, engine", between);
  print("fit set itself, engine", conversionError(engine, fit_set));

  expectWithin(now, kEngineMeasured);
  expectWithin(between, kAltitudeSetMeasured);
  expectWithin(second, kFixedMeasured);
  EXPECT_LT(now.ciede2000.p95, third.ciede2000.p95);
  EXPECT_LT(now.ciede2000.max, third.ciede2000.max);
  EXPECT_LT(third.ciede2000.p95, second.ciede2000.p95);
  EXPECT_LT(third.ciede2000.max, second.ciede2000.max);
  EXPECT_LT(second.ciede2000.p95, before.ciede2000.p95);
  EXPECT_LT(second.luminance.p95, before.luminance.p95);
}

}  // namespace
}  // namespace sky::model
