#pragma once
// The scenes of the strategy comparison (docs/strategies.md, `sky-ref strategies`), each one
// radiance value with its truth, and the knobs of every strategy scaled to the scene:
//   slab         DISORT test case 3a (van de Hulst): tau = 1, albedo 1, HG g = 0.75, sun at
//                mu0 = 1; the reflected intensity I/(mu0 F) at mu = 0.5, table 1.01103e-1 / pi.
//   earth-ground the earth preset at 550 nm, camera on the ground, sun zenith 30 deg, view zenith
//                60 deg, 90 deg from the sun's azimuth; truth: the converged successive-orders
//                solver (scattering_orders.h).
//   earth-orbit  the same atmosphere from 400 km, sun zenith 45 deg, view zenith 150 deg (the
//                ground and the air above it), 30 deg from the sun's azimuth; same truth.
//   cloud        the cloud layer of a demo scene (clouds.json), sun as in the scene, no
//                atmosphere, black ground, camera at 6 km looking 20 deg down at azimuth 45 deg
//                onto the sunlit tops; truth: the reference's own cloud path tracer
//                (cloud_image.h, renderCloudRay in full mode, an independent implementation).
//   grid, points the same cloud's density in a 2 km x 2 km column of the layer centred where the
//                camera ray's optical depth reaches 1, as a trilinear grid and as a fitted point set
//                (point_set_medium.h); truth: converged path tracing (delta tracking on the
//                medium's native majorant).
// A scene's problem keeps all orders (max_orders = -1); tests make order-1 variants.
#include <memory>
#include <string>
#include <vector>

#include "cloud_field.h"
#include "majorant_kdtree.h"
#include "photon_map.h"
#include "point_set_medium.h"
#include "scattering_orders.h"

namespace sky::ref::strategy {

struct StrategyScene {
  std::string name, description;
  RenderProblem problem;
  // A typical shadow ray, for the transmittance estimators: towards the sun from the point where
  // the camera ray's optical depth reaches min(1, half its total) (setShadowRay).
  Ray shadow_ray;
  PhotonEmitter emitter;
  double truth = 0, truth_se = 0;  // radiance and its uncertainty (0 for a table value)
  std::string truth_source;
  // Knobs at budget level 0 (the sweep refines them level by level, strategy_runner.h).
  double march_step_m = 1;
  double march_tolerance = 1e-3;
  double photon_radius_m = 1;
  long base_samples = 1000;  // paths (and transmittance samples)
  long base_photons = 10000;  // photons per pass
  int grid_cells = 32;        // generic min-max grid along the longest axis
  KdTreeOptions kdtree;
  std::string storage;        // how the density is stored, in words
  size_t elements = 0;        // texels or particles of a stored density
  // Earth scenes only: the atmosphere and the query, for the orders solver.
  std::shared_ptr<const Atmosphere> atmosphere;
  ViewQuery query;
};

void setShadowRay(StrategyScene& scene);

StrategyScene makeSlabScene();
// 550 nm. truth left 0: computeOrdersTruth fills it.
StrategyScene makeEarthScene(bool orbit);
// The converged orders solver's radiance for every earth scene of `scenes` (one solve, its
// grid from `options`); truth_se = 0.15% (the solver's measured agreement with the unbiased
// path tracer in docs/reference.md, daytime: |diff| <= 0.136%).
void computeOrdersTruth(std::vector<StrategyScene*> scenes, const OrdersOptions& options);

struct CloudSceneSpec {
  CloudParams params;          // from the demo scene (ambient is ignored: no sky light)
  double sun_zenith_deg = 75, sun_azimuth_deg = 0;
  clouds::VolumeSizes volume_sizes;
  double grid_texel_m = 25;    // the grid scene's texel
  double point_spacing_m = 50; // the point scene's lattice
  int threads = 0;
};
StrategyScene makeCloudScene(const CloudSceneSpec& spec);
// The grid and point-set columns of the same cloud (truth left 0: computeSelfTruth).
StrategyScene makeCloudGridScene(const CloudSceneSpec& spec);
StrategyScene makeCloudPointsScene(const CloudSceneSpec& spec);
// The column's box (world frame) and the field both column scenes sample.
Box cloudColumnBox(const CloudSceneSpec& spec);
std::shared_ptr<const CloudField> sharedCloudField(const CloudSceneSpec& spec);

// Truth by the reference's cloud path tracer (renderCloudRay, full mode) with `paths` paths.
void computeCloudTruth(StrategyScene& scene, const CloudSceneSpec& spec, long paths, int threads, bool progress);
// Order 1 only (sets max_orders = 1): the cloud image's deterministic single-scattering
// quadrature (renderCloudRay, single mode; truth_se = its step-halving error estimate).
void computeCloudSingleScatteringTruth(StrategyScene& scene, const CloudSceneSpec& spec);
// Truth by delta tracking on the native majorant with `paths` paths (seed 2^32 + 7, apart from
// every seed of the sweep).
void computeSelfTruth(StrategyScene& scene, long paths, int threads, bool progress);

}  // namespace sky::ref::strategy
