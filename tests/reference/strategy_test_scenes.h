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

#include "sky/model/atmosphere_file.h"
#include "reference/single_scattering.h"
#include "reference/strategy_scenes.h"
#include "reference/cloud_scene.h"
#include "sky/scene.h"

namespace sky::ref::strategy::test {

struct TestScene {
  StrategyScene scene;  // problem.max_orders set; truth and truth_se filled
  long paths = 0;       // per seed for the path-traced strategies
  long quadrature_paths = 0;  // per seed for uniform and analytic (0: not run, too slow there)
  // Slow suite, optically thick scenes: the same scene at order 1 with its single-scattering
  // truth, for uniform sampling (with all orders its weight is a product of per-bounce factors
  // of up to sigma_t L / P_c ~ 60 in the cloud: the sample mean of 1e4 paths sits far below the
  // mean and its standard error is meaningless; measured -48% +- 5% on the grid column).
  std::shared_ptr<StrategyScene> order1;
};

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

inline std::vector<TestScene> strategyTestScenes(bool full, long truth_paths = 400000) {
  std::vector<TestScene> out;
  out.push_back({makeSlabScene(), full ? 100000 : 4000, full ? 100000 : 4000, nullptr});
  for (bool orbit : {false, true}) {
    TestScene t{makeEarthScene(orbit), full ? 40000 : 3000, full ? 20000 : 1000, nullptr};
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
  const CloudSceneSpec cs = demoCloudSpec(full);
  TestScene cloud{makeCloudScene(cs), full ? 20000 : 2000, full ? 400 : 0, nullptr};
  if (full) {
    computeCloudTruth(cloud.scene, cs, truth_paths, 0, false);
    cloud.order1 = std::make_shared<StrategyScene>(cloud.scene);
    computeCloudSingleScatteringTruth(*cloud.order1, cs);
  } else {
    computeCloudSingleScatteringTruth(cloud.scene, cs);
  }
  out.push_back(std::move(cloud));
  for (bool points : {false, true}) {
    TestScene col{points ? makeCloudPointsScene(cs) : makeCloudGridScene(cs), full ? 20000 : 2000,
                  full ? 400 : (points ? 150 : 300), nullptr};
    auto single = [](StrategyScene& sc) {
      sc.problem.max_orders = 1;
      const QuadratureEstimate q = singleScatteringQuadrature(sc.problem);
      sc.truth = q.value;
      sc.truth_se = q.error;
      sc.truth_source = "deterministic single-scattering quadrature";
    };
    if (full) {
      computeSelfTruth(col.scene, truth_paths, 0, false);
      col.order1 = std::make_shared<StrategyScene>(col.scene);
      single(*col.order1);
    } else {
      single(col.scene);
    }
    out.push_back(std::move(col));
  }
  return out;
}

}  // namespace sky::ref::strategy::test
