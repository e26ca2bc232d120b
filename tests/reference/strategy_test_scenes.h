#pragma once
// The comparison scenes as the strategy tests use them, each with a truth from an independent
// implementation. Default suite: the slab with all orders (DISORT table); the earth views, the
// cloud and its stored columns at order 1 (single scattering: single_scattering.h for the earth,
// the cloud image's quadrature for the cloud, the deterministic quadrature of
// strategy_path_tracer.h for the columns), with small noise volumes (32^3 base) and coarse columns
// (50 m texels, 100 m lattice). Slow suite (`full`): all orders everywhere, the default volumes
// and columns, truths from the converged orders solver and from path tracing.
#include <string>
#include <vector>

#include "reference/atmosphere_file.h"
#include "reference/single_scattering.h"
#include "reference/strategy_scenes.h"
#ifdef SKY_DEMO_CLOUD_SCENE
#include "reference/cloud_scene.h"
#endif

namespace sky::ref::strategy::test {

struct TestScene {
  StrategyScene scene;  // problem.max_orders set; truth and truth_se filled
  long paths = 0;       // per seed for the path-traced strategies
  long quadrature_paths = 0;  // per seed for uniform and analytic (0: not run, too slow there)
};

#ifdef SKY_DEMO_CLOUD_SCENE
inline CloudSceneSpec demoCloudSpec(bool full) {
  const sky::Scene scene = sky::loadSceneFile(SKY_DEMO_CLOUD_SCENE);
  CloudSceneSpec cs;
  cs.params = cloudParamsFromScene(scene, atmosphereFromScene(scene).bottom_radius_m);
  cs.sun_zenith_deg = scene.sun.zenith_deg;
  cs.sun_azimuth_deg = scene.sun.azimuth_deg;
  if (!full) {
    cs.volume_sizes = {32, 16, 32, 64};
    cs.grid_texel_m = 50;
    cs.point_spacing_m = 100;
  }
  return cs;
}
#endif

inline std::vector<TestScene> strategyTestScenes(bool full, long truth_paths = 400000) {
  std::vector<TestScene> out;
  out.push_back({makeSlabScene(), full ? 100000 : 4000, full ? 100000 : 4000});
  for (bool orbit : {false, true}) {
    TestScene t{makeEarthScene(orbit), full ? 40000 : 3000, full ? 20000 : 1000};
    if (!full) {
      t.scene.problem.max_orders = 1;
      t.scene.truth = singleScattering(*t.scene.atmosphere, t.scene.query).radiance[0];
      t.scene.truth_se = 1e-6 * t.scene.truth;  // quadrature to ~1e-8; the disc is not averaged at these suns
      t.scene.truth_source = "single_scattering.h";
    }
    out.push_back(std::move(t));
  }
  if (full) {
    std::vector<StrategyScene*> earth{&out[1].scene, &out[2].scene};
    computeOrdersTruth(earth, {});
  }
#ifdef SKY_DEMO_CLOUD_SCENE
  const CloudSceneSpec cs = demoCloudSpec(full);
  TestScene cloud{makeCloudScene(cs), full ? 20000 : 2000, full ? 400 : 0};
  if (full) computeCloudTruth(cloud.scene, cs, truth_paths, 0, false);
  else computeCloudSingleScatteringTruth(cloud.scene, cs);
  out.push_back(std::move(cloud));
  for (bool points : {false, true}) {
    TestScene col{points ? makeCloudPointsScene(cs) : makeCloudGridScene(cs), full ? 20000 : 2000,
                  full ? 400 : (points ? 150 : 300)};
    if (full) {
      computeSelfTruth(col.scene, truth_paths, 0, false);
    } else {
      col.scene.problem.max_orders = 1;
      const QuadratureEstimate q = singleScatteringQuadrature(col.scene.problem);
      col.scene.truth = q.value;
      col.scene.truth_se = q.error;
      col.scene.truth_source = "deterministic single-scattering quadrature";
    }
    out.push_back(std::move(col));
  }
#endif
  return out;
}

}  // namespace sky::ref::strategy::test
