// The free-flight samplers and transmittance estimators of strategy_tracking.h against brute-force
// integrals on heterogeneous media (a smooth grid, a particle set) and the homogeneous slab:
// every unbiased sampler's weighted event density is T sigma_t (checked through the escape
// probability and a collision moment), every unbiased transmittance estimator's mean is exp(-tau),
// marching converges at second order, and majorant violations are counted and make the path
// tracer throw.
#include <gtest/gtest.h>

#include <cstdio>

#include "reference/majorant_kdtree.h"
#include "reference/strategy_path_tracer.h"
#include "strategy_test_util.h"

namespace sky::ref::strategy {
namespace {

using test::bruteForceFlight;
using test::unit;

struct Case {
  const char* name;
  std::shared_ptr<const Medium> medium;
  Ray ray;
};

std::vector<Case> cases() {
  SlabSpec slab;
  slab.tau = 2;
  slab.phase.kind = PhaseFunction::Kind::Uniform;
  return {{"grid", test::smoothGridMedium(), {{-0.2, 0.1, 0.3}, unit(1, 0.8, 0.3)}},
          {"points", test::randomPointSetMedium(), {{-0.1, 0.5, 0.45}, unit(1, 0.05, 0.1)}},
          {"slab", makeSlabMedium(slab), {{0, 0, 0}, unit(0.6, 0, -0.8)}}};
}

std::vector<std::pair<std::string, std::shared_ptr<const MajorantSource>>> sources(const std::shared_ptr<const Medium>& m) {
  KdTreeOptions ko;
  ko.max_nodes = 4096;
  return {{"global", std::make_shared<GlobalMajorant>(m)},
          {"grid", std::make_shared<MinMaxGridMajorant>(m, 8)},
          {"kdtree", std::make_shared<KdTreeMajorant>(m, ko)},
          {"native", m->nativeMajorant()}};
}

struct Mean {
  double value = 0, se = 0;
};
template <class F>
Mean sampleMean(long n, std::uint64_t seed, F&& f) {
  double s = 0, s2 = 0;
  for (long i = 0; i < n; ++i) {
    Rng rng(seed, static_cast<std::uint64_t>(i));
    const double x = f(rng);
    s += x;
    s2 += x * x;
  }
  const double m = s / static_cast<double>(n);
  return {m, std::sqrt(std::max(0.0, s2 / static_cast<double>(n) - m * m) / static_cast<double>(n - 1))};
}

TEST(StrategyFreeFlight, WeightedEventDensityIsTransmittanceTimesSigma) {
  for (const Case& c : cases()) {
    const RayExtent e = c.medium->extent(c.ray);
    ASSERT_FALSE(e.empty) << c.name;
    const double ta = e.t_in, tb = e.t_out;
    auto g = [&](double t) { return (t - ta) / (tb - ta); };  // a collision moment
    double exact_g = 0, exact_T = 0;
    bruteForceFlight(*c.medium, c.ray, ta, tb, g, exact_g, exact_T);
    std::vector<std::pair<std::string, std::unique_ptr<FreeFlightSampler>>> samplers;
    samplers.emplace_back("uniform", makeUniformFlight());
    samplers.emplace_back("analytic", makeAnalyticFlight());
    for (auto& [name, src] : sources(c.medium)) samplers.emplace_back("delta-" + name, makeDeltaFlight(src));
    for (auto& [name, f] : samplers) {
      TrackStats st;
      // Both tallies from the same flights: the escape weight and the weighted collision moment.
      const long n = name == "uniform" || name == "analytic" ? 4000 : 20000;
      double s1[2] = {0, 0}, s2[2] = {0, 0};
      for (long i = 0; i < n; ++i) {
        Rng rng(3, static_cast<std::uint64_t>(i));
        const Flight fl = f->sample(*c.medium, c.ray, ta, tb, rng, st);
        const double x[2] = {fl.collided ? 0.0 : fl.weight, fl.collided ? fl.weight * g(fl.t) : 0.0};
        for (int k = 0; k < 2; ++k) {
          s1[k] += x[k];
          s2[k] += x[k] * x[k];
        }
      }
      Mean m[2];
      for (int k = 0; k < 2; ++k) {
        m[k].value = s1[k] / static_cast<double>(n);
        m[k].se = std::sqrt(std::max(0.0, s2[k] / static_cast<double>(n) - m[k].value * m[k].value) / static_cast<double>(n - 1));
      }
      EXPECT_EQ(st.violations, 0) << c.name << " " << name;
      EXPECT_NEAR(m[0].value, exact_T, 4 * m[0].se + 1e-9) << c.name << " " << name << " escape";
      EXPECT_NEAR(m[1].value, exact_g, 4 * m[1].se + 1e-9) << c.name << " " << name << " collision moment";
      std::printf("%-6s %-14s T %.5f: %.5f +- %.5f   moment %.5f: %.5f +- %.5f\n", c.name, name.c_str(), exact_T,
                  m[0].value, m[0].se, exact_g, m[1].value, m[1].se);
    }
  }
}

TEST(StrategyTransmittance, UnbiasedEstimatorsMatchExactTransmittance) {
  for (const Case& c : cases()) {
    const RayExtent e = c.medium->extent(c.ray);
    TrackStats st;
    const double exact = std::exp(-opticalDepth(*c.medium, c.ray, e.t_in, e.t_out, st));
    double g = 0, brute = 0;
    bruteForceFlight(*c.medium, c.ray, e.t_in, e.t_out, [](double) { return 0.0; }, g, brute);
    EXPECT_NEAR(exact, brute, 1e-6 * exact) << c.name << ": quadrature against the midpoint rule";
    for (auto& [name, src] : sources(c.medium)) {
      const std::unique_ptr<TransmittanceEstimator> est[3] = {
          makeTrackLengthTransmittance(src), makeRatioTransmittance(src, false), makeRatioTransmittance(src, true)};
      for (const auto& t : est) {
        const Mean m = sampleMean(20000, 9, [&](Rng& rng) { return t->estimate(*c.medium, c.ray, e.t_in, e.t_out, rng, st); });
        EXPECT_NEAR(m.value, exact, 4 * m.se + 1e-12) << c.name << " " << t->name();
        std::printf("%-6s %-24s %.5f +- %.5f (exact %.5f)\n", c.name, t->name().c_str(), m.value, m.se, exact);
      }
    }
    EXPECT_EQ(st.violations, 0) << c.name;
  }
}

TEST(StrategyTransmittance, RatioTrackingBeatsTrackLengthAndResidualBeatsRatio) {
  // Standard errors of the three estimators on the same majorant (a 32^3 min-max grid over the
  // particle set, whose cell minima make a useful control), 20000 samples each. Measured:
  // track-length 3.50e-3, ratio 2.46e-3 (0.70x), residual ratio 1.46e-3 (0.59x of ratio).
  const Case c = cases()[1];
  const RayExtent e = c.medium->extent(c.ray);
  const auto kd = std::make_shared<MinMaxGridMajorant>(c.medium, 32);
  TrackStats st;
  auto se = [&](const TransmittanceEstimator& t) {
    return sampleMean(20000, 21, [&](Rng& rng) { return t.estimate(*c.medium, c.ray, e.t_in, e.t_out, rng, st); }).se;
  };
  const double s_track = se(*makeTrackLengthTransmittance(kd)), s_ratio = se(*makeRatioTransmittance(kd, false)),
               s_resid = se(*makeRatioTransmittance(kd, true));
  std::printf("SE track-length %.2e, ratio %.2e, residual ratio %.2e\n", s_track, s_ratio, s_resid);
  EXPECT_LT(s_ratio, 0.85 * s_track);
  EXPECT_LT(s_resid, 0.8 * s_ratio);
}

TEST(StrategyMarching, FixedStepConvergesAndAdaptiveMeetsItsTolerance) {
  // The particle set (smooth kernels): each halving of the step cuts the optical-depth error by
  // at least 3x (measured 5.7x, 54x, 133x from 0.2 m: faster than the midpoint rule's 4x once the
  // step resolves the kernels).
  const Case c = cases()[1];
  const RayExtent e = c.medium->extent(c.ray);
  TrackStats st;
  const double exact = opticalDepth(*c.medium, c.ray, e.t_in, e.t_out, st);
  double t_hit = 0;
  double err[4];
  for (int k = 0; k < 4; ++k) {
    MarchOptions m;
    m.step_m = 0.2 / (1 << k);
    err[k] = std::abs(marchOpticalDepth(*c.medium, c.ray, e.t_in, e.t_out, kInf, m, st, t_hit) - exact);
  }
  std::printf("fixed step 0.2, 0.1, 0.05, 0.025 m: |tau error| %.2e %.2e %.2e %.2e (tau %.4f)\n", err[0], err[1], err[2],
              err[3], exact);
  for (int k = 1; k < 4; ++k) EXPECT_LT(err[k], err[k - 1] / 3) << "step " << 0.2 / (1 << k);
  for (double tol : {1e-3, 1e-5}) {
    MarchOptions m;
    m.adaptive = true;
    m.step_m = 0.05;
    m.tolerance = tol;
    TrackStats s;
    const double a = marchOpticalDepth(*c.medium, c.ray, e.t_in, e.t_out, kInf, m, s, t_hit);
    const double steps = static_cast<double>(s.evaluations) / 3;
    std::printf("adaptive tolerance %.0e: |tau error| %.2e after %.0f trial steps\n", tol, std::abs(a - exact), steps);
    EXPECT_LT(std::abs(a - exact), tol * steps);
  }
}

TEST(StrategyAnalytic, InversionRoundTripsAndSlabClosedForms) {
  for (const Case& c : cases()) {
    const RayExtent e = c.medium->extent(c.ray);
    TrackStats st;
    const double total = opticalDepth(*c.medium, c.ray, e.t_in, e.t_out, st);
    for (double target : {0.01, 0.3, 0.5 * total, 0.99 * total}) {
      const double t = invertOpticalDepth(*c.medium, c.ray, e.t_in, e.t_out, target, st);
      ASSERT_TRUE(t < e.t_out) << c.name;
      EXPECT_NEAR(opticalDepth(*c.medium, c.ray, e.t_in, t, st), target, 1e-8 * std::max(1.0, target)) << c.name;
    }
    EXPECT_EQ(invertOpticalDepth(*c.medium, c.ray, e.t_in, e.t_out, total * 1.01 + 1e-6, st), kInf) << c.name;
  }
  // Slab: closed form against the quadrature of the same medium.
  SlabSpec s;
  s.tau = 2;
  const auto slab = makeSlabMedium(s);
  const Ray r{{0, 0, 0}, unit(0.6, 0, -0.8)};
  TrackStats st;
  EXPECT_NEAR(opticalDepth(*slab, r, 0, 2.5, st), 2.5, 1e-15);
  EXPECT_NEAR(integrateSigmaT(*slab, r, 0, 2.5, st), 2.5, 1e-12);
}

// A source whose majorant is 0.3 of the truth: the trackers must notice.
class TooSmall final : public MajorantSource {
 public:
  explicit TooSmall(std::shared_ptr<const MajorantSource> s) : s_(std::move(s)) {}
  std::string name() const override { return "too-small"; }
  double channelSigmaT(const Vec3& p, int c) const override { return s_->channelSigmaT(p, c); }
  void segments(const Ray& r, double ta, double tb, int c, std::vector<Segment>& out) const override {
    s_->segments(r, ta, tb, c, out);
    for (Segment& g : out) {
      g.hi0 *= 0.3;
      g.exact = false;
    }
  }
  size_t memoryBytes() const override { return 0; }

 private:
  std::shared_ptr<const MajorantSource> s_;
};

TEST(StrategyMajorants, ViolationsAreCountedAndFatal) {
  const Case c = cases()[0];
  const auto bad = std::make_shared<TooSmall>(std::make_shared<GlobalMajorant>(c.medium));
  const RayExtent e = c.medium->extent(c.ray);
  TrackStats st;
  Rng rng(1, 1);
  for (int i = 0; i < 200; ++i) makeDeltaFlight(bad)->sample(*c.medium, c.ray, e.t_in, e.t_out, rng, st);
  EXPECT_GT(st.violations, 0);
  EXPECT_GT(st.worst_ratio, 1.5);
  RenderProblem pb;
  pb.medium = c.medium;
  pb.camera = c.ray;
  RunOptions o;
  o.samples = 1000;
  o.threads = 1;
  EXPECT_THROW(pathTrace(pb, *makeDeltaFlight(bad), *makeRatioTransmittance(bad, false), o), std::runtime_error);
  EXPECT_THROW(transmittanceAlongCamera(pb, *makeRatioTransmittance(bad, true), o), std::runtime_error);
}

}  // namespace
}  // namespace sky::ref::strategy
