// Slow: the strategy comparison with all orders on every scene at the sweep's sizes (default
// noise volumes, 25 m grid and 50 m point columns), against the converged orders solver (earth),
// the reference cloud path tracer (cloud, 4e5 paths) and converged path tracing (columns, 4e5
// paths): every unbiased path-traced strategy's mean over 4 seeds within 3 sigma of the truth
// (sigma combining the seeds' pooled SE and the truth's), the standard errors against the spread
// of the seeds (chi-square over all scenes), and every kd-tree built on the real media free of
// majorant violations (a violation throws). Uniform sampling runs at order 1 on the thick scenes
// (cloud and columns, see strategy_test_scenes.h): with all orders its standard error is not
// trustworthy there at any budget this suite can afford.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "../strategy_test_scenes.h"
#include "reference/strategy_runner.h"

namespace sky::ref::strategy {
namespace {

double chiSquareQuantile(double k, double z) {
  const double a = 2 / (9 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

TEST(StrategiesSlow, UnbiasedStrategiesMatchTheTruthWithAllOrders) {
  const auto scenes = test::strategyTestScenes(true, 400000);
  const std::vector<std::string> names{"uniform",      "analytic",     "delta-global",          "delta-grid",
                                       "delta-kdtree", "delta-native", "delta-kdtree-residual", "delta-kdtree-tracklength"};
  std::map<std::string, std::pair<double, int>> chi2;
  for (const test::TestScene& t : scenes) {
    StrategyFactory all(t.scene, 0);
    std::unique_ptr<StrategyFactory> single;
    if (t.order1) single = std::make_unique<StrategyFactory>(*t.order1, 0);
    std::printf("%s: truth %.6e +- %.1e (%s)\n", t.scene.name.c_str(), t.scene.truth, t.scene.truth_se,
                t.scene.truth_source.c_str());
    if (t.order1)
      std::printf("  order 1: truth %.6e +- %.1e (%s)\n", t.order1->truth, t.order1->truth_se, t.order1->truth_source.c_str());
    for (const std::string& name : names) {
      const bool quadrature = name == "uniform" || name == "analytic";
      const long paths = quadrature ? t.quadrature_paths : t.paths;
      if (paths == 0) continue;
      // Uniform sampling at order 1 where the scene is optically thick (see TestScene::order1).
      const bool first_order = name == "uniform" && t.order1;
      const StrategyScene& s = first_order ? *t.order1 : t.scene;
      StrategyFactory& f = first_order ? *single : all;
      std::vector<double> x, se;
      double cpu = 0;
      for (int k = 0; k < 4; ++k) {
        const StrategyFactory::PathStrategy st = f.path(name, 0);
        RunOptions o;
        o.samples = paths;
        o.seed = 5000 + static_cast<std::uint64_t>(k);
        const Estimate e = pathTrace(s.problem, *st.flight, *st.shadow, o);
        x.push_back(e.value);
        se.push_back(e.std_error);
        cpu += e.cpu_seconds;
      }
      double mean = 0, v = 0, c2 = 0;
      for (size_t k = 0; k < x.size(); ++k) {
        mean += x[k] / 4;
        v += se[k] * se[k];
      }
      for (size_t k = 0; k < x.size(); ++k) c2 += (x[k] - mean) * (x[k] - mean) / (se[k] * se[k]);
      const double pooled = std::sqrt(v) / 4, sigma = std::hypot(pooled, s.truth_se);
      std::printf("  %-26s %.6e +- %.1e (%+.2f sigma, %+.3f%%), %ld paths x 4, %.1f s%s\n", name.c_str(), mean, pooled,
                  (mean - s.truth) / sigma, 100 * (mean / s.truth - 1), paths, cpu, first_order ? " (order 1)" : "");
      EXPECT_NEAR(mean, s.truth, 3 * sigma) << s.name << " " << name;
      chi2[name].first += c2;
      chi2[name].second += 3;
    }
  }
  for (const auto& [name, c] : chi2) {
    const double lo = chiSquareQuantile(c.second, -3.29), hi = chiSquareQuantile(c.second, 3.29);
    std::printf("%-26s chi2 %.1f on %d dof (99.9%% range %.1f - %.1f)\n", name.c_str(), c.first, c.second, lo, hi);
    EXPECT_GT(c.first, lo) << name;
    EXPECT_LT(c.first, hi) << name;
  }
}

}  // namespace
}  // namespace sky::ref::strategy
