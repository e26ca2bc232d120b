#pragma once
// An adaptive kd-tree of majorants over the density (the scheme the theory credits for fast
// unbiased Woodcock tracking; Yue et al. 2010 build it from a cost model): leaves are boxes with
// conservative bounds lo <= sigma_t <= hi from Medium::sigmaTBounds, and a leaf is split where
// that lowers the expected work of delta tracking. For random lines crossing a convex box
// (Cauchy: the measure of lines hitting it is S/4, their mean chord 4V/S) the expected number
// of tentative collisions is proportional to hi V and the number of visits to S/4, so a leaf
// costs
//     C(box) = hi V + c_t S / 4                      (c_t: a visit in units of a tentative event)
// and splitting it by a plane of area A gains  hi V - hi_L V_L - hi_R V_R - c_t A / 2.
// The build is level by level (all leaves of a level evaluate their best split in parallel,
// candidate planes at k / candidates of each axis), splits every leaf with a positive gain while
// the node budget lasts (largest gains first), and never splits an axis below min_extent_m.
// A greedy build stalls where no single plane lowers hi (both halves still hold the densest
// part); a leaf whose bound is loose by more than a visit, (hi - lo) V > c_t S / 4, is then split
// at the middle of its longest axis anyway, and a final bottom-up pass collapses every subtree
// whose leaves cost more than its root as one leaf.
// Outside the medium's structure box the tree falls back to the global majorant.
#include <functional>
#include <memory>
#include <vector>

#include "strategy_majorants.h"

namespace sky::ref::strategy {

struct KdTreeOptions {
  int max_nodes = 1 << 17;      // node budget (internal nodes + leaves)
  int max_depth = 48;
  double traversal_cost = 1.0;  // c_t
  double min_extent_m = 0;      // 0: Medium::featureLength() / 4
  int candidates = 8;           // planes per axis at k / candidates, k = 1 .. candidates - 1
  int threads = 0;
};

class KdTreeMajorant final : public MajorantSource {
 public:
  KdTreeMajorant(std::shared_ptr<const Medium> medium, const KdTreeOptions& options = {});
  std::string name() const override { return "kdtree"; }
  double channelSigmaT(const Vec3& p, int) const override { return medium_->sigmaT(p); }
  void segments(const Ray& ray, double ta, double tb, int channel, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override { return nodes_.size() * sizeof(Node); }

  size_t nodeCount() const { return nodes_.size(); }
  size_t leafCount() const { return (nodes_.size() + 1) / 2; }  // a full binary tree
  int depth() const { return depth_; }
  double buildSeconds() const { return build_seconds_; }
  // Expected-work model of the tree and of the global majorant alone: sum of C over the leaves.
  double modelCost() const { return model_cost_; }
  double rootCost() const { return root_cost_; }
  // Every leaf with its box and bounds (tests check the bounds against the density).
  void forEachLeaf(const std::function<void(const Box&, double lo, double hi)>& f) const;

 private:
  struct Node {
    double split = 0;  // inner: plane position; leaf: unused
    double hi = 0, lo = 0;
    int axis = -1;     // -1: leaf
    int child = 0;     // inner: index of the left child (the right one follows it)
  };
  void prune(double c_t);
  std::shared_ptr<const Medium> medium_;
  Box box_;
  double global_ = 0;
  std::vector<Node> nodes_;
  int depth_ = 0;
  double build_seconds_ = 0, model_cost_ = 0, root_cost_ = 0;
};

}  // namespace sky::ref::strategy
