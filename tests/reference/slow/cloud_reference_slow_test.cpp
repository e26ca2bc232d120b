// Slow cloud reference checks (label "slow"): section 4's full-size volumes, and a real cloud
// scene rendered at two quadrature steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../cloud_test_util.h"
#include "sky/model/atmosphere_file.h"
#include "reference/cloud_image.h"

namespace sky::ref {
namespace {

TEST(CloudReferenceSlow, MajorantBoundsDensityWithFullSizeVolumes) {
  CloudParams p;
  p.coverage = 0.7;
  p.offset_m[0] = -3.3e6;
  p.time_s = 1234;
  const CloudField f(p);
  EXPECT_EQ(f.volumes()->base.n, 128);
  EXPECT_GT(f.baseMax(), 0.5);
  EXPECT_LE(f.baseMax(), 1.0);
  const MajorantCheck c = checkMajorantOnRandomSegments(f, 100000, 16);
  EXPECT_EQ(c.violations, 0);
  EXPECT_GT(c.nonzero, 1000);
  std::printf("full-size majorant: mean sigma / sigma_maj %.3f over %d positive segments\n", c.mean_ratio, c.nonzero);
}

// A partly cloudy layer (coverage 0.35: about 40% of the columns hold cloud; at the default
// 0.5 the layer is overcast and its base almost black in single scattering) from 1 km below it,
// looking up at 20 deg, sun at zenith 60: the single mode at the default steps against half the
// steps. Their difference is ~3/4 of the default's error; it must stay well below the GPU
// gate (2%), and the default image's own step-halving estimate must be of its size.
TEST(CloudReferenceSlow, SingleModeStepHalvingOnARealScene) {
  const Atmosphere atm = loadPreset("earth", {680, 550, 440});
  CloudParams p;
  p.planet_radius_m = atm.bottom_radius_m;
  p.coverage = 0.35;
  const CloudField f(p);
  CloudCamera cam;
  cam.altitude_m = 500;
  cam.pitch_deg = 20;
  cam.width = 12;
  cam.height = 7;
  const CloudSun sun{60, 0};
  CloudImageOptions opt;
  const CloudImage coarse = renderCloudImage(atm, f, cam, sun, opt);
  opt.step_m /= 2;
  opt.sun_step_m /= 2;
  const CloudImage fine = renderCloudImage(atm, f, cam, sun, opt);
  double num = 0, den = 0, est2 = 0, t_num = 0, t_est2 = 0;
  for (size_t k = 0; k < coarse.radiance.size(); ++k) {
    num += (coarse.radiance[k] - fine.radiance[k]) * (coarse.radiance[k] - fine.radiance[k]);
    den += fine.radiance[k] * fine.radiance[k];
    est2 += coarse.radiance_se[k] * coarse.radiance_se[k];
  }
  for (size_t k = 0; k < coarse.transmittance.size(); ++k) {
    t_num += (coarse.transmittance[k] - fine.transmittance[k]) * (coarse.transmittance[k] - fine.transmittance[k]);
    t_est2 += coarse.transmittance_se[k] * coarse.transmittance_se[k];
  }
  ASSERT_GT(den, 0);
  const double rel = std::sqrt(num / den), rel_est = std::sqrt(est2 / den);
  std::printf("step halving: L_c relative RMS difference %.2e, the default image's estimate %.2e; T_c RMS "
              "difference %.2e, estimate %.2e (%.1f s, %.1f s)\n",
              rel, rel_est, std::sqrt(t_num / static_cast<double>(coarse.transmittance.size())),
              std::sqrt(t_est2 / static_cast<double>(coarse.transmittance.size())), coarse.seconds, fine.seconds);
  EXPECT_LT(rel, 3e-3);
  EXPECT_GT(rel_est, 0.25 * rel);  // the estimate is of the right size, not blind to it
  EXPECT_LT(rel_est, 8 * rel + 1e-5);
  for (size_t k = 0; k < coarse.transmittance.size(); ++k)
    EXPECT_NEAR(coarse.transmittance[k], fine.transmittance[k], 1e-3);
}

TEST(CloudReferenceSlow, FullModeOnARealSceneIsFiniteAndAboveSingle) {
  const Atmosphere atm = loadPreset("earth", {680, 550, 440});
  CloudParams p;
  p.planet_radius_m = atm.bottom_radius_m;
  const CloudField f(p);
  CloudCamera cam;
  cam.altitude_m = 500;
  cam.pitch_deg = 20;
  cam.width = 4;
  cam.height = 3;
  const CloudSun sun{60, 0};
  CloudImageOptions opt;
  const CloudImage single = renderCloudImage(atm, f, cam, sun, opt);
  opt.mode = CloudImageMode::Full;
  opt.spp = 32;
  opt.ambient_radiance = Spectrum{0.0, 0.0, 0.0};  // sun only, comparable with single
  const CloudImage full = renderCloudImage(atm, f, cam, sun, opt);
  double s = 0, fsum = 0, se2 = 0;
  for (size_t k = 0; k < full.radiance.size(); ++k) {
    ASSERT_TRUE(std::isfinite(full.radiance[k]));
    ASSERT_GE(full.radiance[k], 0);
    s += single.radiance[k];
    fsum += full.radiance[k];
    se2 += full.radiance_se[k] * full.radiance_se[k];
  }
  std::printf("full vs single (sum over pixels): %.4g +- %.2g vs %.4g; %.1f scattering events per path, %.1f s\n",
              fsum, std::sqrt(se2), s, static_cast<double>(full.scattering_events) / static_cast<double>(full.paths),
              full.seconds);
  EXPECT_GT(fsum, s - 3 * std::sqrt(se2));  // all orders >= the first
}

}  // namespace
}  // namespace sky::ref
