// The LUT sky in twilight and on the limb against the all-orders reference (issue 11).
//
// Twilight: equirect captures (kTwilightW x kTwilightH, the half towards azimuth 0..180 deg from
// the sun; ground included) at camera 0, 1 and 10 km, sun zenith 90-108 deg. Limb: perspective
// captures aimed at the tangent altitude 30 km from 36000 km and 100 km (kLimbCases). Metric:
// relative error per pixel and channel where the reference exceeds 1e-4 of the view's brightest
// value (below, deep in the planet's shadow, the radiance is ~0 and its relative error
// meaningless), pooled per band of sun zenith (90-102 and 102-108 deg, the two targets)
// and over the lit limb cases from 36000 km and from 100 km apart.
//
// Gates: the measured errors (docs/atmosphere.md, "Twilight and the limb") times the margin
// stated next to each bound; where they miss the targets (median / p95 / max <= 2 / 6 /
// 12% at 90-102 deg, median / p95 <= 5 / 15% at 102-108 deg, limb max <= 5%) the targets are
// printed beside them.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "atmosphere/atmosphere_params.h"
#include "gl_test_env.h"
#include "reference_queries.h"
#include "sky/renderer.h"

namespace sky::test {
namespace {

class SkyTwilightTest : public GlTest {};

struct Stats {
  double median = 0, p95 = 0, max = 0;
  size_t count = 0;
};

Stats summarize(std::vector<double> rel) {
  Stats s;
  if (rel.empty()) return s;
  std::sort(rel.begin(), rel.end());
  s.count = rel.size();
  s.median = rel[rel.size() / 2];
  s.p95 = rel[static_cast<size_t>(0.95 * static_cast<double>(rel.size() - 1))];
  s.max = rel.back();
  return s;
}

void print(const char* what, const Stats& s) {
  std::printf("  %-44s %5zu values: median %7.2f%%  p95 %7.2f%%  max %7.2f%%\n", what, s.count, 100 * s.median,
              100 * s.p95, 100 * s.max);
}

// Where a view's largest relative error is: its query's direction, the channel, the signed error.
struct Worst {
  double rel = -1, signed_rel = 0, view_zenith_deg = 0, view_azimuth_deg = 0;
  int channel = 0;
};

// Relative errors of `img` (pixels i < columns of every row) against `ref` from `qi` on, where the
// reference exceeds 1e-4 of the view's maximum; advances qi past the view. Also checks every
// value is finite and non-negative.
std::vector<double> viewErrors(const Image& img, int columns, const std::vector<std::vector<double>>& ref,
                               const std::vector<ReferenceQuery>& queries, size_t& qi, double signed_mean[3],
                               Worst& worst) {
  const size_t n = static_cast<size_t>(img.height) * static_cast<size_t>(columns);
  double ref_max = 0;
  for (size_t k = 0; k < n; ++k)
    for (size_t c = 0; c < 3; ++c) ref_max = std::max(ref_max, ref[qi + k][c]);
  std::vector<double> rel;
  double sum[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (int j = 0; j < img.height; ++j) {
    for (int i = 0; i < columns; ++i, ++qi) {
      for (int c = 0; c < 3; ++c) {
        const double got = img.at(i, j, c);
        EXPECT_TRUE(std::isfinite(got) && got >= 0.0) << "pixel " << i << "," << j;
        const double want = ref[qi][static_cast<size_t>(c)];
        if (!(want > 1e-4 * ref_max)) continue;
        rel.push_back(std::abs(got - want) / want);
        if (rel.back() > worst.rel) {
          worst = {rel.back(), (got - want) / want, queries[qi].view_zenith_deg, queries[qi].view_azimuth_deg, c};
        }
        sum[c] += (got - want) / want;
        ++count[c];
      }
    }
  }
  for (int c = 0; c < 3; ++c) signed_mean[c] = count[c] ? sum[c] / count[c] : 0.0;
  return rel;
}

void printWorst(const Worst& w) {
  static const char* const kNm[3] = {"680", "550", "440"};
  std::printf("      its max at view zenith %.1f, azimuth %.1f deg from the sun, %s nm: %+.2f%%\n", w.view_zenith_deg,
              w.view_azimuth_deg, kNm[w.channel], 100 * w.signed_rel);
}

TEST_F(SkyTwilightTest, SkyAndGroundAtSunZenith90To108WithinMeasuredBounds) {
  const std::vector<ReferenceQuery> queries = twilightQueries();
  const auto ref = referenceRadiance(loadChannelAtmosphere("earth", ""), queries, "sky-twilight-earth");
  Renderer renderer(glContext());
  std::vector<double> civil, deep;  // sun zenith 90-102, 102-108 (102 in both: the bands meet there)
  size_t qi = 0;
  for (double alt : kTwilightAltitudes) {
    for (double sun : kTwilightSunZeniths) {
      Scene s = equirectScene(kTwilightW, kTwilightH, alt, sun);
      s.sky.sun_disc = false;
      renderer.setScene(s);
      renderer.renderFrame();
      const Image img = renderer.readRadiance();
      double mean[3];
      Worst worst;
      const std::vector<double> rel = viewErrors(img, kTwilightW / 2, ref, queries, qi, mean, worst);
      char what[96];
      std::snprintf(what, sizeof what, "camera %5.0f m, sun %5.1f (mean %+6.1f %+6.1f %+6.1f%%)", alt, sun, 100 * mean[0],
                    100 * mean[1], 100 * mean[2]);
      print(what, summarize(rel));
      printWorst(worst);
      if (sun <= 102.0) civil.insert(civil.end(), rel.begin(), rel.end());
      if (sun >= 102.0) deep.insert(deep.end(), rel.begin(), rel.end());
    }
  }
  const Stats a = summarize(civil), b = summarize(deep);
  print("sun zenith 90-102 (target 2 / 6 / 12%)", a);
  print("sun zenith 102-108 (target 5 / 15% median / p95)", b);
  // Measured 2026-12-25 (EGL and OSMesa, both llvmpipe, identical to the printed digits;
  // docs/atmosphere.md), the Mie source from the Mie table, the sky-view LUT folded to azimuth
  // 0-180 deg at 96 x 144 texels and 40 steps: 90-102 deg median 0.36%, p95 2.58%, max 9.36%;
  // 102-108 deg median 2.13%, p95 12.2%, max 32.5%. Every target met. With 192 x 108 texels over
  // the full turn the 90-102 max was 12.05% (camera 10 km, sun 102, view zenith 92.5 deg towards
  // the sun, 440 nm: too few rows above that camera's horizon); with the Mie source from the
  // degree-3 SH 38.5% (camera 1 km, views down through the shadowed air).
  // Bounds: measured x 1.25 (margin for other drivers' float order and transcendental functions;
  // the two backends here agree exactly); 9.36% x 1.25 stays under the 12% target.
  constexpr double kMargin = 1.25;
  EXPECT_LT(a.median, kMargin * 0.0036);
  EXPECT_LT(a.p95, kMargin * 0.0258);
  EXPECT_LT(a.max, kMargin * 0.0936);
  EXPECT_LT(b.median, kMargin * 0.0213);
  EXPECT_LT(b.p95, kMargin * 0.122);
  EXPECT_LT(b.max, kMargin * 0.325);
}

TEST_F(SkyTwilightTest, LimbFrom36000KmAnd100KmWithinMeasuredBound) {
  const ref::Atmosphere atm = loadChannelAtmosphere("earth", "");
  const std::vector<ReferenceQuery> queries = limbQueries(atm.bottom_radius_m);
  const auto ref = referenceRadiance(atm, queries, "sky-limb-earth");
  Renderer renderer(glContext());
  std::vector<double> orbit, near;  // the lit limb from 36000 km and from 100 km
  size_t qi = 0;
  for (const LimbCase& c : kLimbCases) {
    Scene s;
    s.width = kLimbW;
    s.height = kLimbH;
    s.camera.projection = Projection::Perspective;
    s.camera.altitude_m = c.altitude_m;
    s.camera.heading_deg = c.heading_deg;
    s.camera.pitch_deg = limbPitchDeg(atm.bottom_radius_m, c.altitude_m);
    s.camera.fov_deg = c.fov_deg;
    s.sun.zenith_deg = c.sun_zenith_deg;
    s.sky.sun_disc = false;
    renderer.setScene(s);
    renderer.renderFrame();
    const Image img = renderer.readRadiance();
    double mean[3];
    Worst worst;
    const std::vector<double> rel = viewErrors(img, kLimbW, ref, queries, qi, mean, worst);
    char what[96];
    std::snprintf(what, sizeof what, "camera %8.0f km, sun %4.0f, heading %3.0f%s", c.altitude_m / 1e3,
                  c.sun_zenith_deg, c.heading_deg, c.night ? " (night limb)" : "");
    print(what, summarize(rel));
    printWorst(worst);
    std::vector<double>& pool = c.altitude_m > 1e6 ? orbit : near;
    if (!c.night) pool.insert(pool.end(), rel.begin(), rel.end());
  }
  const Stats o = summarize(orbit), n = summarize(near);
  print("lit limb from 36000 km (target max 5%)", o);
  print("from 100 km (target max 5%)", n);
  // Measured 2026-12-25 (EGL and OSMesa, both llvmpipe, identical digits; docs/atmosphere.md):
  // from 36000 km median 0.21%, p95 0.50%, max 1.87%; from 100 km median 0.10%, p95 0.50%, max
  // 0.91%: the target (max 5%) is met by both. Before, 6.9% from 36000 km at the planet's edge
  // (the float entry point, now from the impact parameter, ray_sphere.glsl) and 6.37% from 100 km
  // towards the twilight ground (march steps dense at the top, now at the ground end,
  // scattering_march.glsl). Bounds: measured x 1.25 (driver and float-order differences).
  constexpr double kMargin = 1.25;
  EXPECT_LT(o.max, kMargin * 0.0187);
  EXPECT_LT(n.max, kMargin * 0.0091);
}

}  // namespace
}  // namespace sky::test
