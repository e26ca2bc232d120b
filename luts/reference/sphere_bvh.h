#pragma once
// A bounding-volume hierarchy over spheres (centre, radius): the particles of a point-set medium
// (radius = kernel support) and the photons of a photon map (radius = kernel radius). Nodes hold
// the box of their spheres and, for the point set, a per-node value (the sum of the peak kernel
// values below it, an upper bound of what the node's particles add anywhere). Built by median
// splits of the longest axis of the centres' box, leaves of at most `leaf_size` spheres.
// Queries: every sphere containing a point; every sphere a ray segment crosses, with its chord.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "strategy_medium.h"

namespace sky::ref::strategy {

class SphereBvh {
 public:
  struct Node {
    Box box;
    double value = 0;            // sum of the items' values (see build)
    std::uint32_t first = 0;     // leaf: first item in order(); inner: left child index
    std::uint32_t count = 0;     // leaf: item count; inner: 0 (right child = left + 1)
  };
  SphereBvh() = default;
  // centres, radii and per-item values (may be empty: 0) of n items.
  void build(const std::vector<Vec3>& centres, const std::vector<double>& radii, const std::vector<double>& values,
             int leaf_size = 8);

  // f(item) for every sphere with |p - c| <= r.
  template <class F>
  void forEachContaining(const Vec3& p, F&& f) const;
  // f(item, t_enter, t_exit, d2) for every sphere the segment o + t d, t in [ta, tb], crosses:
  // its chord clipped to [ta, tb] and the squared distance d2 of its centre from the line.
  template <class F>
  void forEachCrossed(const Ray& ray, double ta, double tb, F&& f) const;
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  size_t memoryBytes() const { return nodes_.size() * sizeof(Node) + order_.size() * sizeof(std::uint32_t); }
  bool empty() const { return nodes_.empty(); }

  const Vec3& centre(std::uint32_t i) const { return c_[i]; }
  double radius(std::uint32_t i) const { return r_[i]; }

 private:
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> c_;
  std::vector<double> r_;
};

// Slab test of a box against [t0, t1] of a ray with precomputed inverse direction.
inline bool boxHit(const Box& b, const Ray& r, const double inv[3], double& t0, double& t1) {
  const double o[3] = {r.o.x, r.o.y, r.o.z};
  const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  for (int a = 0; a < 3; ++a) {
    double u = (lo[a] - o[a]) * inv[a], v = (hi[a] - o[a]) * inv[a];
    if (u > v) std::swap(u, v);
    if (u != u) u = -kInf;  // 0 * inf: the ray lies in the slab's plane, keep the range
    if (v != v) v = kInf;
    t0 = u > t0 ? u : t0;
    t1 = v < t1 ? v : t1;
    if (t0 > t1) return false;
  }
  return true;
}

template <class F>
void SphereBvh::forEachContaining(const Vec3& p, F&& f) const {
  if (nodes_.empty()) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!n.box.contains(p)) continue;
    if (n.count > 0) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        const std::uint32_t i = order_[k];
        const double dx = p.x - c_[i].x, dy = p.y - c_[i].y, dz = p.z - c_[i].z;
        if (dx * dx + dy * dy + dz * dz <= r_[i] * r_[i]) f(i);
      }
      continue;
    }
    stack[top++] = n.first;
    stack[top++] = n.first + 1;
  }
}

template <class F>
void SphereBvh::forEachCrossed(const Ray& ray, double ta, double tb, F&& f) const {
  if (nodes_.empty() || !(tb > ta)) return;
  const double inv[3] = {1 / ray.d.x, 1 / ray.d.y, 1 / ray.d.z};
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    double t0 = ta, t1 = tb;
    if (!boxHit(n.box, ray, inv, t0, t1)) continue;
    if (n.count > 0) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        const std::uint32_t i = order_[k];
        // Chord of the sphere: t = s +- sqrt(r^2 - d^2), s the closest approach.
        const double ox = c_[i].x - ray.o.x, oy = c_[i].y - ray.o.y, oz = c_[i].z - ray.o.z;
        const double s = ox * ray.d.x + oy * ray.d.y + oz * ray.d.z;
        const double px = ox - s * ray.d.x, py = oy - s * ray.d.y, pz = oz - s * ray.d.z;
        const double d2 = px * px + py * py + pz * pz, r2 = r_[i] * r_[i];
        if (d2 > r2) continue;
        const double h = std::sqrt(r2 - d2);
        const double a = std::max(ta, s - h), b = std::min(tb, s + h);
        if (a < b) f(i, a, b, d2);
      }
      continue;
    }
    stack[top++] = n.first;
    stack[top++] = n.first + 1;
  }
}

}  // namespace sky::ref::strategy
