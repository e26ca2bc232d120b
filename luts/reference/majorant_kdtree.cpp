#include "majorant_kdtree.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "parallel.h"

namespace sky::ref::strategy {

namespace {

double component(const Vec3& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
void setComponent(Vec3& v, int a, double x) { (a == 0 ? v.x : (a == 1 ? v.y : v.z)) = x; }

double leafCost(const Box& b, double hi, double c_t) { return hi * b.volume() + c_t * b.area() / 4; }

struct Split {
  int axis = -1;
  double pos = 0, gain = 0;
  double lo[2] = {0, 0}, hi[2] = {0, 0};
};

}  // namespace

KdTreeMajorant::KdTreeMajorant(std::shared_ptr<const Medium> medium, const KdTreeOptions& opt)
    : medium_(std::move(medium)), box_(medium_->structureBox()), global_(medium_->globalSigmaTMax()) {
  if (opt.max_nodes < 1 || opt.max_nodes > (1 << 26)) throw std::invalid_argument("kd-tree: max_nodes must be in [1, 2^26]");
  if (opt.candidates < 2 || opt.candidates > 64) throw std::invalid_argument("kd-tree: candidates must be in [2, 64]");
  // The traversal stack holds one entry per level.
  if (opt.max_depth < 0 || opt.max_depth > 120) throw std::invalid_argument("kd-tree: max_depth must be in [0, 120]");
  if (!(opt.traversal_cost >= 0)) throw std::invalid_argument("kd-tree: traversal_cost must be >= 0");
  if (!(box_.volume() > 0)) throw std::invalid_argument("kd-tree: the medium's structure box is empty");
  const auto start = std::chrono::steady_clock::now();
  const double min_extent = opt.min_extent_m > 0 ? opt.min_extent_m : medium_->featureLength() / 4;
  const double c_t = opt.traversal_cost;

  struct Pending {
    int node;
    Box box;
    int depth;
  };
  Node root;
  medium_->sigmaTBounds(box_, root.lo, root.hi);
  nodes_.push_back(root);
  root_cost_ = leafCost(box_, root.hi, c_t);
  std::vector<Pending> level{{0, box_, 0}};
  while (!level.empty()) {
    // Best split of every leaf of this level (in parallel: the bound queries dominate).
    std::vector<Split> best(level.size());
    std::vector<double> key(level.size(), 0.0);
    std::vector<char> forced(level.size(), 0);
    parallelFor(level.size(), opt.threads, [&](size_t i) {
      const Pending& p = level[i];
      const Node& n = nodes_[static_cast<size_t>(p.node)];
      const double parent = leafCost(p.box, n.hi, c_t);
      Split& s = best[i];
      if (p.depth >= opt.max_depth || !(n.hi > 0)) return;
      auto evaluate = [&](int a, double pos, Split& out) {
        Box l = p.box, r = p.box;
        setComponent(l.hi, a, pos);
        setComponent(r.lo, a, pos);
        double llo, lhi, rlo, rhi;
        medium_->sigmaTBounds(l, llo, lhi);
        medium_->sigmaTBounds(r, rlo, rhi);
        out.axis = a;
        out.pos = pos;
        out.hi[0] = std::min(lhi, n.hi);  // a child's bound never needs to exceed its parent's
        out.hi[1] = std::min(rhi, n.hi);
        out.lo[0] = std::max(llo, n.lo);
        out.lo[1] = std::max(rlo, n.lo);
        out.gain = parent - leafCost(l, out.hi[0], c_t) - leafCost(r, out.hi[1], c_t);
      };
      int longest = -1;
      double longest_ext = 0;
      for (int a = 0; a < 3; ++a) {
        const double lo = component(p.box.lo, a), ext = component(p.box.hi, a) - lo;
        if (ext >= 2 * min_extent && ext > longest_ext) {
          longest = a;
          longest_ext = ext;
        }
        for (int k = 1; k < opt.candidates; ++k) {
          const double f = static_cast<double>(k) / opt.candidates;
          if (ext * f < min_extent || ext * (1 - f) < min_extent) continue;
          Split c;
          evaluate(a, lo + ext * f, c);
          if (c.gain > s.gain) s = c;
        }
      }
      if (s.axis >= 0 && s.gain > 1e-12 * root_cost_) {
        key[i] = s.gain;
        return;
      }
      // No plane pays at once, but the bound is loose by more than a visit costs: split at the
      // middle anyway (a greedy build stalls where both halves still hold the densest part);
      // the pruning pass below undoes the splits that never pay.
      const double looseness = (n.hi - n.lo) * p.box.volume() - c_t * p.box.area() / 4;
      if (longest >= 0 && looseness > 0) {
        evaluate(longest, component(p.box.lo, longest) + 0.5 * longest_ext, s);
        key[i] = looseness;
        forced[i] = 1;
      } else {
        s.axis = -1;
      }
    });
    std::vector<size_t> order;
    for (size_t i = 0; i < level.size(); ++i)
      if (best[i].axis >= 0) order.push_back(i);
    // Splits that pay at once come first (largest gain first), then the forced ones (loosest
    // first): the node budget goes where it buys the most.
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return forced[a] != forced[b] ? forced[a] < forced[b] : key[a] > key[b];
    });
    std::vector<Pending> next;
    for (size_t i : order) {
      if (nodes_.size() + 2 > static_cast<size_t>(opt.max_nodes)) break;
      const Pending& p = level[i];
      const Split& s = best[i];
      const int child = static_cast<int>(nodes_.size());
      nodes_[static_cast<size_t>(p.node)].axis = s.axis;
      nodes_[static_cast<size_t>(p.node)].split = s.pos;
      nodes_[static_cast<size_t>(p.node)].child = child;
      for (int c = 0; c < 2; ++c) {
        Node n;
        n.lo = s.lo[c];
        n.hi = s.hi[c];
        nodes_.push_back(n);
        Box b = p.box;
        setComponent(c == 0 ? b.hi : b.lo, s.axis, s.pos);
        next.push_back({child + c, b, p.depth + 1});
      }
    }
    level.swap(next);
  }
  prune(c_t);
  model_cost_ = 0;
  forEachLeaf([&](const Box& b, double, double hi) { model_cost_ += leafCost(b, hi, c_t); });
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Bottom up: a subtree whose leaves cost more than its root as one leaf is collapsed (the
// forced splits that never paid), then the nodes are renumbered depth first.
void KdTreeMajorant::prune(double c_t) {
  std::vector<double> cost(nodes_.size(), 0.0);
  std::vector<Box> boxes(nodes_.size());
  std::vector<int> order;  // parents before children
  boxes[0] = box_;
  order.push_back(0);
  for (size_t k = 0; k < order.size(); ++k) {
    const Node& n = nodes_[static_cast<size_t>(order[k])];
    if (n.axis < 0) continue;
    Box l = boxes[static_cast<size_t>(order[k])], r = l;
    setComponent(l.hi, n.axis, n.split);
    setComponent(r.lo, n.axis, n.split);
    boxes[static_cast<size_t>(n.child)] = l;
    boxes[static_cast<size_t>(n.child) + 1] = r;
    order.push_back(n.child);
    order.push_back(n.child + 1);
  }
  for (size_t k = order.size(); k-- > 0;) {
    Node& n = nodes_[static_cast<size_t>(order[k])];
    const double as_leaf = leafCost(boxes[static_cast<size_t>(order[k])], n.hi, c_t);
    if (n.axis < 0) {
      cost[static_cast<size_t>(order[k])] = as_leaf;
      continue;
    }
    const double split = cost[static_cast<size_t>(n.child)] + cost[static_cast<size_t>(n.child) + 1];
    if (as_leaf <= split) {
      n.axis = -1;
      cost[static_cast<size_t>(order[k])] = as_leaf;
    } else {
      cost[static_cast<size_t>(order[k])] = split;
    }
  }
  // Renumber the reachable nodes, children adjacent.
  std::vector<Node> kept{nodes_[0]};
  std::vector<int> from{0};
  depth_ = 0;
  std::vector<int> depth{0};
  for (size_t k = 0; k < kept.size(); ++k) {
    if (kept[k].axis < 0) continue;
    const int old_child = kept[k].child;
    kept[k].child = static_cast<int>(kept.size());
    for (int c = 0; c < 2; ++c) {
      kept.push_back(nodes_[static_cast<size_t>(old_child + c)]);
      depth.push_back(depth[k] + 1);
      depth_ = std::max(depth_, depth[k] + 1);
    }
  }
  nodes_.swap(kept);
}

void KdTreeMajorant::forEachLeaf(const std::function<void(const Box&, double, double)>& f) const {
  struct Item {
    int node;
    Box box;
  };
  std::vector<Item> stack{{0, box_}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const Node& n = nodes_[static_cast<size_t>(it.node)];
    if (n.axis < 0) {
      f(it.box, n.lo, n.hi);
      continue;
    }
    Box l = it.box, r = it.box;
    setComponent(l.hi, n.axis, n.split);
    setComponent(r.lo, n.axis, n.split);
    stack.push_back({n.child, l});
    stack.push_back({n.child + 1, r});
  }
}

void KdTreeMajorant::segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const {
  segmentsWithFallback(box_, ray, ta, tb, global_, out, [&](double t0, double t1) {
    struct Item {
      int node;
      double t0, t1;
    };
    Item stack[128];
    int top = 0;
    Item cur{0, t0, t1};
    for (;;) {
      const Node& n = nodes_[static_cast<size_t>(cur.node)];
      if (n.axis < 0) {
        if (n.hi > 0 && cur.t1 > cur.t0) appendConstantSegment(out, cur.t0, cur.t1, n.hi, n.lo);
        if (top == 0) break;
        cur = stack[--top];
        continue;
      }
      const double o = component(ray.o, n.axis), d = component(ray.d, n.axis);
      // The child on the origin's side of the plane is crossed first.
      const bool left_first = o < n.split || (o == n.split && d <= 0);
      const int near = left_first ? n.child : n.child + 1, far = left_first ? n.child + 1 : n.child;
      if (d == 0) {
        cur.node = near;
        continue;
      }
      const double t_split = (n.split - o) / d;
      if (t_split >= cur.t1 || t_split <= 0) {
        cur.node = near;
      } else if (t_split <= cur.t0) {
        cur.node = far;
      } else {
        if (top < 128) stack[top++] = {far, t_split, cur.t1};
        cur = {near, cur.t0, t_split};
      }
    }
  });
}

}  // namespace sky::ref::strategy
