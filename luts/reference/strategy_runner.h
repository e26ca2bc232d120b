#pragma once
// The sweep of `sky-ref strategies` (docs/strategies.md): every strategy on a scene at growing
// budgets, one row per run with its estimate, standard error, error against the truth, CPU
// time and memory.
//
// Radiance strategies (one path tracer, strategy_path_tracer.h, with the free-flight sampler /
// NEE transmittance estimator named; photon maps, photon_map.h; the orders solver):
//   uniform, analytic                uniform distance / optical-depth inversion, exact T
//   march-fixed, march-adaptive      marching for both (biased)
//   delta-global, delta-grid, delta-kdtree, delta-native
//                                    delta tracking + ratio tracking on that majorant
//   delta-kdtree-residual            ... residual ratio tracking (control: the leaf minimum)
//   delta-kdtree-tracklength         ... the 0/1 track-length estimator
//   photon-map, photon-map-small     beam radiance estimate at r0 and r0 / 4 (biased)
//   photon-map-progressive           radius shrinking from r0 (consistent)
//   orders                           successive orders on coarse grids (earth scenes)
// Transmittance of the scene's shadow ray (StrategyScene::shadow_ray; truth: exact quadrature):
//   march-fixed, march-adaptive, track-length-*, ratio-*, residual-ratio-* on global / grid /
//   kdtree / native.
// Budget level k: paths base_samples 4^k; march step h0 2^(-k/2), tolerance tol0 4^-k; photons
// per pass base_photons 4^k (8 passes); progressive: 8 4^k passes of base_photons; orders: grid
// k of four. A strategy stops at the first level past max_seconds of CPU time (its last run is
// cut there and flagged), or when the next level would take more than 1.5 max_seconds.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "strategy_scenes.h"

namespace sky::ref::strategy {

struct StrategyRow {
  std::string scene, quantity, strategy;
  bool unbiased = true;
  int level = 0;
  long budget = 0;           // paths, samples, photons, or grid nodes
  std::string budget_unit;
  double cpu_seconds = 0, wall_seconds = 0, setup_seconds = 0;
  double estimate = 0, std_error = 0, truth = 0, truth_se = 0;
  size_t memory_bytes = 0;
  long long evaluations = 0, tentative = 0;
  bool stopped_early = false;
  std::string knob;          // step, tolerance, radius or grid of the run
  double error() const { return estimate - truth; }
  // SE = 0 (deterministic, or samples that all agreed): |error|. Unbiased strategies: SE (their
  // means are tested against the truths). Biased ones: sqrt(SE^2 + bias^2), the squared bias
  // estimated as max(0, error^2 - SE^2 - truth_se^2).
  double rmse() const;
  // 1 / (MSE t) with the relative MSE (rmse / truth)^2: comparable across scenes, s^-1
  // (infinite for an exact deterministic result).
  double efficiency() const;
};

// Builds the strategies of a scene by name: the majorant structures once (with their build
// times), the samplers and estimators per budget level.
class StrategyFactory {
 public:
  StrategyFactory(const StrategyScene& scene, int threads);
  ~StrategyFactory();
  // "global", "grid", "kdtree" or "native"; built on first use.
  std::shared_ptr<const MajorantSource> majorant(const std::string& name);
  double setupSeconds(const std::string& majorant_name) const;
  std::string kdtreeNote() const;
  struct PathStrategy {
    std::unique_ptr<FreeFlightSampler> flight;
    std::unique_ptr<TransmittanceEstimator> shadow;
    bool unbiased = true;
    std::string knob, majorant;  // the knob at this level; the majorant structure used ("" if none)
  };
  // A path-traced radiance strategy (uniform ... delta-kdtree-tracklength) at budget level k.
  PathStrategy path(const std::string& name, int level);
  MarchOptions march(bool adaptive, int level) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
std::vector<std::string> pathTracedStrategyNames();

struct SweepOptions {
  int levels = 4;
  double max_seconds = 60;
  std::vector<std::string> only;  // strategy names (empty: all)
  bool transmittance = true;
  std::uint64_t seed = 1;
  int threads = 0;
  bool progress = false;
};

std::vector<std::string> radianceStrategyNames();
std::vector<std::string> transmittanceStrategyNames();

// Every selected strategy on `scene` (truth set); `emit` gets each row as soon as it is measured.
void runStrategies(const StrategyScene& scene, const SweepOptions& options,
                   const std::function<void(const StrategyRow&)>& emit);

std::string strategyCsvHeader();
std::string strategyCsvLine(const StrategyRow& row);
// For each (scene, quantity, strategy): its row at the highest level reached.
std::vector<StrategyRow> finalRows(const std::vector<StrategyRow>& rows);

}  // namespace sky::ref::strategy
