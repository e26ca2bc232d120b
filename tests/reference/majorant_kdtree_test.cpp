// The adaptive kd-tree of majorants (majorant_kdtree.h) and the generic min-max grid: their
// bounds are never below the density (nor the control above it) anywhere in a leaf or cell, on
// every kind of medium (grid, point set, cloud layer, atmosphere); their segments tile a ray;
// the tree lowers the expected work it was built for; and a tree built on bounds that are too
// small is caught by the trackers (violations counted and fatal, as for the existing grid).
#include <gtest/gtest.h>

#include <cstdio>

#include "sky/model/atmosphere_file.h"
#include "reference/majorant_kdtree.h"
#include "reference/strategy_path_tracer.h"
#include "strategy_test_util.h"

namespace sky::ref::strategy {
namespace {

struct Named {
  const char* name;
  std::shared_ptr<const Medium> medium;
};

std::vector<Named> media() {
  CloudParams cp;
  cp.coverage = 0.5;
  CloudFieldOptions fo;
  fo.volume_sizes = {32, 16, 32, 64};
  auto field = std::make_shared<const CloudField>(cp, fo);
  return {{"grid", test::smoothGridMedium()},
          {"points", test::randomPointSetMedium()},
          {"cloud", makeCloudMedium(field, 0, 0, 3000)},
          {"atmosphere", makeAtmosphereMedium(loadPreset("earth", {550}), 0)}};
}

Vec3 inBox(const Box& b, Rng& rng) {
  return {b.lo.x + rng.uniform() * (b.hi.x - b.lo.x), b.lo.y + rng.uniform() * (b.hi.y - b.lo.y),
          b.lo.z + rng.uniform() * (b.hi.z - b.lo.z)};
}

// sigma_t at `samples` random points spread over the leaves against each leaf's [lo, hi].
long countViolations(const KdTreeMajorant& kd, const Medium& m, long samples, std::uint64_t seed) {
  std::vector<std::tuple<Box, double, double>> leaves;
  kd.forEachLeaf([&](const Box& b, double lo, double hi) { leaves.emplace_back(b, lo, hi); });
  Rng rng(seed, 0);
  long bad = 0;
  const long per = std::max(1L, samples / static_cast<long>(leaves.size()));
  for (const auto& [b, lo, hi] : leaves)
    for (long k = 0; k < per; ++k) {
      const double s = m.sigmaT(inBox(b, rng));
      if (s > hi * (1 + 1e-9) + 1e-300 || s < lo * (1 - 1e-9) - 1e-300) ++bad;
    }
  return bad;
}

TEST(MajorantKdTree, BoundsHoldInEveryLeafOfEveryMedium) {
  for (const Named& n : media()) {
    KdTreeOptions o;
    o.max_nodes = 1 << 14;
    o.traversal_cost = 0.25;  // a finer tree than the default: more leaves to check
    const KdTreeMajorant kd(n.medium, o);
    const long bad = countViolations(kd, *n.medium, 40000, 5);
    std::printf("%-10s %6zu nodes depth %2d, model cost %.3g of the root's %.3g, violations %ld\n", n.name,
                kd.nodeCount(), kd.depth(), kd.modelCost(), kd.rootCost(), bad);
    EXPECT_EQ(bad, 0) << n.name;
    EXPECT_LE(kd.modelCost(), kd.rootCost() * (1 + 1e-12)) << n.name << ": pruning keeps only splits that pay";
    EXPECT_EQ(kd.nodeCount() % 2, 1u) << n.name << ": a full binary tree";
  }
}

TEST(MajorantKdTree, LowersTheModelCostWhereTheDensityIsUneven) {
  // The particles leave empty space a tree cuts away (default options: model cost 0.13x of the
  // global majorant's, measured); the grid's smooth blob fills most of its box, and a tree pays
  // only once a leaf visit is cheap against a tentative collision (traversal cost 0.25: 0.85x).
  // The asserted bounds are 0.2x and 0.9x.
  for (const Named& n : media()) {
    const std::string name = n.name;
    if (name == "atmosphere" || name == "cloud") continue;
    KdTreeOptions o;
    if (name == "grid") o.traversal_cost = 0.25;
    const KdTreeMajorant kd(n.medium, o);
    std::printf("%-8s default options: %zu nodes, model cost %.3f of the root's\n", n.name, kd.nodeCount(),
                kd.modelCost() / kd.rootCost());
    EXPECT_LT(kd.modelCost(), (name == "grid" ? 0.9 : 0.2) * kd.rootCost()) << n.name;
  }
}

TEST(MajorantStructures, SegmentsTileTheRayAndBoundTheDensity) {
  Rng rng(9, 0);
  for (const Named& n : media()) {
    KdTreeOptions o;
    o.max_nodes = 1 << 12;
    const std::shared_ptr<const MajorantSource> sources[3] = {std::make_shared<KdTreeMajorant>(n.medium, o),
                                                              std::make_shared<MinMaxGridMajorant>(n.medium, 16),
                                                              n.medium->nativeMajorant()};
    const Box box = n.medium->structureBox();
    long bad = 0, gaps_with_density = 0;
    for (int k = 0; k < 200; ++k) {
      const Vec3 a = inBox(box, rng);
      const double cz = 2 * rng.uniform() - 1, phi = 6.283185307179586 * rng.uniform(), sz = std::sqrt(1 - cz * cz);
      const Ray ray{a, {sz * std::cos(phi), sz * std::sin(phi), cz}};
      const RayExtent e = n.medium->extent(ray);
      if (e.empty || !(e.t_out > e.t_in)) continue;
      for (const auto& src : sources) {
        for (int c = 0; c < src->channels(); ++c) {
          std::vector<Segment> segs;
          src->segments(ray, e.t_in, e.t_out, c, segs);
          double prev = e.t_in;
          for (const Segment& s : segs) {
            EXPECT_GE(s.t0, prev - 1e-9 * (1 + std::abs(prev))) << n.name << " " << src->name() << ": in order";
            // Where no segment is given the channel's density must be 0.
            if (s.t0 > prev) {
              const double t = prev + rng.uniform() * (s.t0 - prev);
              if (src->channelSigmaT(ray.at(t), c) > 0) ++gaps_with_density;
            }
            for (int q = 0; q < 4; ++q) {
              const double t = s.t0 + rng.uniform() * (s.t1 - s.t0);
              const double sig = src->channelSigmaT(ray.at(t), c);
              if (sig > s.hi(t) * (1 + 1e-9) + 1e-300) ++bad;
            }
            prev = s.t1;
          }
        }
      }
    }
    std::printf("%-10s segments: %ld above-majorant samples, %ld gap samples with density\n", n.name, bad,
                gaps_with_density);
    EXPECT_EQ(bad, 0) << n.name;
    EXPECT_EQ(gaps_with_density, 0) << n.name;
  }
}

// A medium whose box bounds are half the truth: a kd-tree built on it underestimates.
class HalfBounds final : public Medium {
 public:
  explicit HalfBounds(std::shared_ptr<const Medium> m) : m_(std::move(m)) {}
  std::string name() const override { return "half-bounds"; }
  double sigmaT(const Vec3& p) const override { return m_->sigmaT(p); }
  double sigmaS(const Vec3& p) const override { return m_->sigmaS(p); }
  double phase(const Vec3& p, double c) const override { return m_->phase(p, c); }
  double samplePhaseCos(const Vec3& p, Rng& rng) const override { return m_->samplePhaseCos(p, rng); }
  RayExtent extent(const Ray& r) const override { return m_->extent(r); }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    m_->sigmaTBounds(b, lo, hi);
    hi *= 0.5;
  }
  Box structureBox() const override { return m_->structureBox(); }
  double globalSigmaTMax() const override { return 0.5 * m_->globalSigmaTMax(); }
  double featureLength() const override { return m_->featureLength(); }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override { return m_->nativeMajorant(); }
  std::string nativeMajorantName() const override { return m_->nativeMajorantName(); }
  size_t memoryBytes() const override { return 0; }

 private:
  std::shared_ptr<const Medium> m_;
};

TEST(MajorantKdTree, ATreeBelowTheDensityIsCaughtAndFatal) {
  const auto bad_medium = std::make_shared<HalfBounds>(test::smoothGridMedium());
  const auto kd = std::make_shared<KdTreeMajorant>(bad_medium);
  EXPECT_GT(countViolations(*kd, *bad_medium, 20000, 3), 0);
  RenderProblem pb;
  pb.medium = bad_medium;
  pb.camera = {{-0.2, 0.1, 0.3}, test::unit(1, 0.8, 0.3)};
  RunOptions o;
  o.samples = 2000;
  o.threads = 1;
  try {
    pathTrace(pb, *makeDeltaFlight(kd), *makeRatioTransmittance(kd, false), o);
    ADD_FAILURE() << "the path tracer accepted a kd-tree below the density";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("majorant violations"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sky::ref::strategy
