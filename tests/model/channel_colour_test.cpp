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

TEST(ChannelColour, CompiledInMatrixIsTheFitOfTheReference) {
  // luts/data/sky_colour_matrix.csv is written by `sky-ref colour --matrix`; refitting here from
  // the checked-in table must give the same numbers (17 digits; the fit is deterministic).
  const ChannelMatrix fit = fitChannelToXyz(fitSamples(reference()));
  const ChannelMatrix& m = fittedChannelToXyz();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.m[r][c], fit.m[r][c], 1e-12 * std::abs(fit.m[r][c])) << r << c;
  // A matrix file that is not one is an error naming the file.
  EXPECT_THROW(parseChannelMatrix("row,L680,L550,L440\nX,1,2,3\n", "m.csv"), std::runtime_error);
  EXPECT_THROW(parseChannelMatrix("row,L680,L550,L440\nX,1,2,3\nY,1,2,x\nZ,1,2,3\n", "m.csv"), std::runtime_error);
  const ChannelMatrix back = parseChannelMatrix(formatChannelMatrix(fit, "round trip"), "m.csv");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(back.m[r][c], fit.m[r][c]);
}

// Gates: the measured figures of the fitted matrix on the eval set (docs/atmosphere.md,
// "Colour", 2026-12-18) with a 25% margin; the piecewise-linear reconstruction it replaced is
// printed beside it (and must stay the worse one, or the fit has lost its reason).
struct Gate {
  double lum_median, lum_p95, lum_max, de_median, de_p95, de_max;
};
constexpr double kMargin = 1.25;
constexpr Gate kMeasured = {0.00827, 0.0170, 0.0673, 1.184, 4.328, 10.23};

// The alternative measured beside it (not in the engine): one fit per fit-set sun zenith, the
// matrix interpolated linearly in sun zenith (held beyond the ends), as a renderer would set it
// once per frame. Each eval view is converted with its scene's interpolated matrix.
TEST(ChannelColour, SunZenithDependentMatrixOnTheEvalSet) {
  std::vector<double> suns;
  std::vector<ChannelMatrix> fits;
  for (const ColourSample& s : fitSamples(reference()))
    if (std::find(suns.begin(), suns.end(), s.sun_zenith_deg) == suns.end()) suns.push_back(s.sun_zenith_deg);
  std::sort(suns.begin(), suns.end());
  for (double sun : suns) fits.push_back(fitChannelToXyz(select("fit", "sky", sun)));
  auto matrixAt = [&](double sun) {
    if (sun <= suns.front()) return fits.front();
    if (sun >= suns.back()) return fits.back();
    size_t k = 0;
    while (suns[k + 1] < sun) ++k;
    const double t = (sun - suns[k]) / (suns[k + 1] - suns[k]);
    ChannelMatrix m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.m[r][c] = (1 - t) * fits[k].m[r][c] + t * fits[k + 1].m[r][c];
    return m;
  };
  // Scene by scene (its matrix, its white), the per-view errors pooled over the eval set.
  std::vector<double> lum, de;
  for (double sun : kEvalSuns) {
    const ChannelMatrix m = matrixAt(sun);
    for (double alt : kCameras) {
      const std::vector<ColourSample> v = select("eval", "sky", sun, alt);
      double white = 0;
      for (const ColourSample& s : v) white = std::max(white, s.xyz.y);
      for (const ColourSample& s : v) {
        const ViewError e = viewError(m, s, white);
        lum.push_back(std::abs(e.luminance));
        de.push_back(e.ciede2000);
      }
    }
  }
  const Quantiles l = quantiles(lum), d = quantiles(de);
  std::printf("sun-zenith-dependent matrix (fits at %zu sun angles), eval set: luminance |err| median %.2f%%  p95 %.2f%%  "
              "max %.2f%%  CIEDE2000 median %.2f  p95 %.2f  max %.2f\n",
              suns.size(), 100 * l.median, 100 * l.p95, 100 * l.max, d.median, d.p95, d.max);
  // Measured 2026-12-18 (docs/atmosphere.md, "Colour"), 25% margin: it is the better conversion
  // the engine could adopt, so its figures are kept from drifting too.
  EXPECT_LE(l.median, 1.25 * 0.00050);
  EXPECT_LE(d.p95, 1.25 * 1.96);
  EXPECT_LE(d.max, 1.25 * 4.70);
}

TEST(ChannelColour, FittedMatrixMeetsTheMeasuredColourErrorOnTheEvalSet) {
  const ChannelMatrix pl = piecewiseLinearChannelToXyz();
  const ChannelMatrix& fit = fittedChannelToXyz();
  std::printf("eval set, sky and ground views, per sun zenith (all three cameras):\n");
  for (double sun : kEvalSuns) {
    std::vector<ColourSample> v = select("eval", "sky", sun);
    char name[64];
    std::snprintf(name, sizeof name, "sun %2.0f piecewise linear", sun);
    print(name, conversionError(pl, v));
    std::snprintf(name, sizeof name, "sun %2.0f fitted", sun);
    print(name, conversionError(fit, v));
  }
  std::printf("per camera (all sun angles):\n");
  for (double alt : kCameras) {
    std::vector<ColourSample> v;
    for (double sun : kEvalSuns)
      for (const ColourSample& s : select("eval", "sky", sun, alt)) v.push_back(s);
    char name[64];
    std::snprintf(name, sizeof name, "camera %5.0f m piecewise linear", alt);
    print(name, conversionError(pl, v));
    std::snprintf(name, sizeof name, "camera %5.0f m fitted", alt);
    print(name, conversionError(fit, v));
  }
  std::printf("single views from the ground (white: that scene's brightest eval sky view):\n");
  for (double sun : kEvalSuns) {
    double white = 0;
    for (const ColourSample& s : select("eval", "sky", sun, 0)) white = std::max(white, s.xyz.y);
    for (const ColourSample& spot : select("spot", "sky", sun, 0)) {
      for (const ChannelMatrix* m : {&pl, &fit}) {
        const ViewError e = viewError(*m, spot, white);
        std::printf("  sun %2.0f %-8s %-16s luminance %+6.2f%%  CIEDE2000 %5.2f\n", sun,
                    spot.view_zenith_deg == 0 ? "zenith" : "horizon", m == &pl ? "piecewise linear" : "fitted",
                    100 * e.luminance, e.ciede2000);
      }
    }
  }
  std::vector<ColourSample> all = select("eval", "sky");
  const ConversionError before = conversionError(pl, all), after = conversionError(fit, all);
  std::printf("all eval views:\n");
  print("piecewise linear (before)", before);
  print("fitted matrix (engine)", after);
  const std::vector<ColourSample> white = select("eval", "white");
  print("white surface, piecewise linear", conversionError(pl, white));
  print("white surface, fitted", conversionError(fit, white));
  std::vector<ColourSample> fit_set = fitSamples(reference());
  print("fit set itself, fitted", conversionError(fit, fit_set));

  EXPECT_LE(after.luminance.median, kMargin * kMeasured.lum_median);
  EXPECT_LE(after.luminance.p95, kMargin * kMeasured.lum_p95);
  EXPECT_LE(after.luminance.max, kMargin * kMeasured.lum_max);
  EXPECT_LE(after.ciede2000.median, kMargin * kMeasured.de_median);
  EXPECT_LE(after.ciede2000.p95, kMargin * kMeasured.de_p95);
  EXPECT_LE(after.ciede2000.max, kMargin * kMeasured.de_max);
  EXPECT_LT(after.ciede2000.p95, before.ciede2000.p95);
  EXPECT_LT(after.luminance.p95, before.luminance.p95);
}

}  // namespace
}  // namespace sky::model
