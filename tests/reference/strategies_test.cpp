// The strategy comparison in small (docs/strategies.md; the long sweep is `sky-ref strategies`
// and tests/reference/slow/strategies_slow_test.cpp): on every scene, every unbiased path-traced
// strategy's mean over independent seeds lies within 3 sigma of an independent truth, the
// standard errors they report match the spread of the seeds (a chi-square over all seeds and
// scenes), and the biased marchers converge on the camera rays as their cost grows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "reference/strategy_runner.h"
#include "strategy_test_scenes.h"

namespace sky::ref::strategy {
namespace {

// Wilson-Hilferty: the p-quantile of chi-square with k degrees of freedom (z: normal quantile).
double chiSquareQuantile(double k, double z) {
  const double a = 2 / (9 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

constexpr int kSeeds = 4;

// Built once for both tests (1.2 s).
const std::vector<test::TestScene>& scenes() {
  static const std::vector<test::TestScene> s = test::strategyTestScenes(false);
  return s;
}

struct Pooled {
  double mean = 0, se = 0, chi2 = 0;
  int dof = 0;
  double cpu = 0;
};

Pooled runSeeds(const StrategyScene& s, StrategyFactory& f, const std::string& name, long paths) {
  Pooled p;
  std::vector<double> x, se;
  for (int k = 0; k < kSeeds; ++k) {
    const StrategyFactory::PathStrategy st = f.path(name, 0);
    RunOptions o;
    o.samples = paths;
    o.seed = 1000 + static_cast<std::uint64_t>(k);
    const Estimate e = pathTrace(s.problem, *st.flight, *st.shadow, o);
    x.push_back(e.value);
    se.push_back(e.std_error);
    p.cpu += e.cpu_seconds;
  }
  double v = 0;
  for (int k = 0; k < kSeeds; ++k) {
    p.mean += x[k] / kSeeds;
    v += se[k] * se[k];
  }
  p.se = std::sqrt(v) / kSeeds;
  for (int k = 0; k < kSeeds; ++k)
    if (se[k] > 0) {
      p.chi2 += (x[k] - p.mean) * (x[k] - p.mean) / (se[k] * se[k]);
      ++p.dof;
    }
  p.dof = std::max(0, p.dof - 1);
  return p;
}

TEST(Strategies, UnbiasedStrategiesMatchTheTruthOnEveryScene) {
  const std::vector<std::string> names{"uniform",      "analytic",     "delta-global",          "delta-grid",
                                       "delta-kdtree", "delta-native", "delta-kdtree-residual", "delta-kdtree-tracklength"};
  std::map<std::string, Pooled> total;
  for (const test::TestScene& t : scenes()) {
    const StrategyScene& s = t.scene;
    StrategyFactory f(s, 0);
    std::printf("%s (orders %s): truth %.6e +- %.1e (%s)\n", s.name.c_str(),
                s.problem.max_orders < 0 ? "all" : std::to_string(s.problem.max_orders).c_str(), s.truth, s.truth_se,
                s.truth_source.c_str());
    for (const std::string& name : names) {
      const bool quadrature = name == "uniform" || name == "analytic";
      const long paths = quadrature ? t.quadrature_paths : t.paths;
      if (paths == 0) continue;
      const Pooled p = runSeeds(s, f, name, paths);
      const double sigma = std::hypot(p.se, s.truth_se);
      std::printf("  %-26s %.6e +- %.1e (%+.2f sigma, %+.3f%%), chi2 %.1f / %d, %.2f s\n", name.c_str(), p.mean, p.se,
                  (p.mean - s.truth) / sigma, 100 * (p.mean / s.truth - 1), p.chi2, p.dof, p.cpu);
      EXPECT_NEAR(p.mean, s.truth, 3 * sigma) << s.name << " " << name;
      Pooled& a = total[name];
      a.chi2 += p.chi2;
      a.dof += p.dof;
    }
  }
  // Every strategy's standard errors against the spread of its seeds: chi-square within its
  // central 99.9% (z = -3.29, +3.29).
  for (const auto& [name, a] : total) {
    const double lo = chiSquareQuantile(a.dof, -3.29), hi = chiSquareQuantile(a.dof, 3.29);
    std::printf("%-26s chi2 %.1f on %d dof (99.9%% range %.1f - %.1f)\n", name.c_str(), a.chi2, a.dof, lo, hi);
    EXPECT_GT(a.chi2, lo) << name << ": standard errors too large for the spread of the seeds";
    EXPECT_LT(a.chi2, hi) << name << ": standard errors too small for the spread of the seeds";
  }
}

TEST(Strategies, MarchersConvergeOnTheCameraRays) {
  // The transmittance of each camera ray (where it is not 0) by marching: fixed steps h0 2^(-k/2)
  // and adaptive tolerances tol0 4^-k, k = 0..5, against the exact quadrature. Single levels are
  // not monotone (texel and noise kinks, error cancellations), so the test compares the tail with
  // the head: max(err_4, err_5) < max(err_0, err_1) / 8. Measured relative T errors (fixed,
  // adaptive): earth-ground 4.6e-4 -> 2.7e-5 / 1.4e-5 and 3.7e-3 -> 8.1e-5 / 6.9e-5; grid column
  // 9.3e-3 -> 2.8e-4 / 4.6e-5 and 3.4e-2 (k = 1) -> 2.1e-3 / 5.4e-5; point column 1.7e-3 ->
  // 1.9e-7 / 1.3e-8 and 1.8e-2 -> 6.6e-4 / 1.4e-4 (the slab is exact at every step).
  for (const test::TestScene& t : scenes()) {
    const StrategyScene& s = t.scene;
    const Medium& m = *s.problem.medium;
    const RayExtent e = m.extent(s.problem.camera);
    if (e.empty || e.hits_surface) continue;
    TrackStats st;
    const double T = std::exp(-opticalDepth(m, s.problem.camera, e.t_in, e.t_out, st, {1e-10, 1e-12, 700}));
    if (T < 1e-6) continue;
    StrategyFactory f(s, 0);
    for (bool adaptive : {false, true}) {
      double err[6];
      std::printf("%-12s %-14s T %.6f:", s.name.c_str(), adaptive ? "adaptive" : "fixed", T);
      for (int k = 0; k < 6; ++k) {
        Rng rng(1, 0);
        const double Tm = makeMarchTransmittance(f.march(adaptive, k))->estimate(m, s.problem.camera, e.t_in, e.t_out, rng, st);
        err[k] = std::abs(Tm - T) / T;
        std::printf(" %.1e", err[k]);
      }
      std::printf("\n");
      if (err[0] < 1e-9) continue;  // exact already (the homogeneous slab)
      EXPECT_LT(std::max(err[4], err[5]), std::max(err[0], err[1]) / 8) << s.name << (adaptive ? " adaptive" : " fixed");
    }
  }
}

}  // namespace
}  // namespace sky::ref::strategy
