// Volumetric photon mapping (photon_map.h) on a conservative isotropic slab (tau 1, sun at mu0 =
// 1, periodic photon emission over a 1 x 1 cell) against the unbiased path tracer: its error is
// the kernel's bias, which falls with the radius; the progressive schedule drives it down as
// passes accumulate; with the camera along the normal the kernel disc never leaves the slab and
// the estimate is unbiased to its noise.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "reference/photon_map.h"
#include "reference/strategy_media.h"

namespace sky::ref::strategy {
namespace {

RenderProblem slab(double mu) {
  SlabSpec s;
  s.tau = 1;
  s.albedo = 1;
  s.phase.kind = PhaseFunction::Kind::Uniform;
  RenderProblem pb;
  pb.medium = makeSlabMedium(s);
  pb.sun.to_sun = {0, 0, 1};
  pb.camera = {{0.3, 0.7, 0}, {std::sqrt(1 - mu * mu), 0, -mu}};
  return pb;
}

PhotonEmitter periodic() {
  PhotonEmitter e;
  e.kind = PhotonEmitter::Kind::Periodic;
  e.period = 1;
  return e;
}

Estimate truth(const RenderProblem& pb) {
  RunOptions o;
  o.samples = 400000;
  o.seed = 17;
  return pathTrace(pb, *makeAnalyticFlight(), *makeExactTransmittance(), o);
}

TEST(PhotonMap, ErrorFallsWithTheRadius) {
  // Camera at mu = 0.5: near the slab's top the kernel's disc, perpendicular to the oblique ray,
  // sticks out of the medium, so the estimate is low by about r (measured -14.3% +- 0.1%, -7.5%
  // +- 0.3%, -4.2% +- 0.6% at r = 0.4, 0.2, 0.1 with 8 x 1e5 photons; truth 0.12104 +- 0.00018).
  // Asserted: each halving of r cuts |error| to below 0.75x (measured 0.52x, 0.56x).
  const RenderProblem pb = slab(0.5);
  const Estimate t = truth(pb);
  const auto flight = makeDeltaFlight(pb.medium->nativeMajorant());
  double prev = 0;
  for (double r : {0.4, 0.2, 0.1}) {
    PhotonMapOptions o;
    o.photons_per_pass = 100000;
    o.passes = 8;
    o.radius_m = r;
    const PhotonMapEstimate e = photonMapRadiance(pb, periodic(), *flight, o);
    const double err = e.estimate.value / t.value - 1;
    std::printf("r %.2f: %.5f +- %.5f, error %+.2f%% +- %.2f%%, %zu photons stored per pass, %.1f MB for a full map\n", r,
                e.estimate.value, e.estimate.std_error, 100 * err, 100 * e.estimate.std_error / t.value,
                e.stored_photons, 1e-6 * static_cast<double>(e.memory_bytes));
    EXPECT_GT(e.memory_bytes, e.stored_photons * 64);
    if (prev != 0) {
      EXPECT_LT(std::abs(err), 0.75 * std::abs(prev)) << "r " << r;
    }
    prev = err;
  }
}

TEST(PhotonMap, ProgressiveRadiusDrivesTheErrorDown) {
  // Radius 0.4 at the first pass, r_{i+1}^2 = r_i^2 (i + 2/3) / (i + 1): 8 passes of 5e4 photons
  // end at r = 0.30 (error measured -12.1% +- 0.5%), 64 passes of 2.5e4 at 0.21 (-9.1% +- 0.2%).
  // Asserted: 64 passes at least 2 points closer to the truth than 8.
  const RenderProblem pb = slab(0.5);
  const Estimate t = truth(pb);
  const auto flight = makeDeltaFlight(pb.medium->nativeMajorant());
  double err[2];
  int k = 0;
  for (int passes : {8, 64}) {
    PhotonMapOptions o;
    o.photons_per_pass = passes == 8 ? 50000 : 25000;
    o.passes = passes;
    o.radius_m = 0.4;
    o.progressive = true;
    const PhotonMapEstimate e = photonMapRadiance(pb, periodic(), *flight, o);
    err[k++] = e.estimate.value / t.value - 1;
    std::printf("%d passes: final r %.3f, error %+.2f%% +- %.2f%%\n", passes, e.final_radius_m, 100 * err[k - 1],
                100 * e.estimate.std_error / t.value);
  }
  EXPECT_LT(std::abs(err[1]), std::abs(err[0]) - 0.02);
}

TEST(PhotonMap, UnbiasedToItsNoiseWhereTheKernelStaysInside) {
  // Camera along the normal (mu = 1): the kernel's disc is horizontal and the boundary bias is
  // gone; left is the smoothing of a radiance that varies only with depth (none laterally).
  const RenderProblem pb = slab(1);
  const Estimate t = truth(pb);
  PhotonMapOptions o;
  o.photons_per_pass = 100000;
  o.passes = 8;
  o.radius_m = 0.3;
  const PhotonMapEstimate e = photonMapRadiance(pb, periodic(), *makeDeltaFlight(pb.medium->nativeMajorant()), o);
  const double sigma = std::hypot(e.estimate.std_error, t.std_error);
  std::printf("mu = 1: photon map %.5f +- %.5f, path tracer %.5f +- %.5f (%+.2f sigma)\n", e.estimate.value,
              e.estimate.std_error, t.value, t.std_error, (e.estimate.value - t.value) / sigma);
  EXPECT_NEAR(e.estimate.value, t.value, 3 * sigma);
}

}  // namespace
}  // namespace sky::ref::strategy
