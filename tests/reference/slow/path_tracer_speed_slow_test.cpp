// Slow: the speed target of the spherical path tracer. Earth preset, camera on the ground, view
// zenith 60 deg, sun zenith 30/45/60 deg, all orders, 3 wavelengths (680, 550, 440 nm): run until
// every wavelength's standard error is <= 0.2% of its radiance; must take under 10 s on 2 threads.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sky/model/atmosphere_file.h"
#include "reference/path_tracer.h"

namespace sky::ref {
namespace {

TEST(PathTracerSlow, OneDirectionAllOrdersTo0p2PercentUnder10s) {
  const Atmosphere a = loadPreset("earth", {680, 550, 440});
  for (double sun_deg : {30.0, 45.0, 60.0}) {
    ViewQuery q;
    q.sun_zenith = sun_deg * std::numbers::pi / 180;
    q.view_zenith = 60 * std::numbers::pi / 180;
    q.view_azimuth = 90 * std::numbers::pi / 180;
    PathTraceOptions o;
    o.samples = 20000000;
    o.seed = 1;
    o.threads = 2;
    o.target_rel_error = 0.002;
    const auto t0 = std::chrono::steady_clock::now();
    const RadianceEstimate e = pathTraceRadiance(a, q, o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("sun zenith %.0f: %ld samples, %.2f s;", sun_deg, e.paths, seconds);
    for (size_t l = 0; l < 3; ++l) {
      EXPECT_LE(e.std_error[l], 0.002 * e.radiance[l]);
      std::printf("  %.5e (%.3f%%)", e.radiance[l], 100 * e.std_error[l] / e.radiance[l]);
    }
    std::printf("\n");
    EXPECT_LT(seconds, 10.0);
  }
}

}  // namespace
}  // namespace sky::ref
