#include "sphere_bvh.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sky::ref::strategy {

void SphereBvh::build(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                      const std::vector<double>& values, int leaf_size) {
  if (centres.size() != radii.size() || (!values.empty() && values.size() != centres.size()))
    throw std::invalid_argument("sphere BVH: centres, radii and values must have the same length");
  if (centres.size() >= (1u << 31)) throw std::invalid_argument("sphere BVH: at most 2^31 items");
  if (leaf_size < 1) throw std::invalid_argument("sphere BVH: leaf_size must be >= 1");
  c_ = centres;
  r_ = radii;
  nodes_.clear();
  order_.resize(c_.size());
  std::iota(order_.begin(), order_.end(), 0u);
  if (c_.empty()) return;
  struct Task {
    std::uint32_t node, first, count;
  };
  nodes_.push_back({});
  std::vector<Task> tasks{{0, 0, static_cast<std::uint32_t>(c_.size())}};
  // Depth is bounded by log2(n / leaf) + 1 < 64 (median splits): the query stacks hold it.
  while (!tasks.empty()) {
    const Task t = tasks.back();
    tasks.pop_back();
    Box box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}}, cbox = box;
    double value = 0;
    for (std::uint32_t k = t.first; k < t.first + t.count; ++k) {
      const std::uint32_t i = order_[k];
      const Vec3& c = c_[i];
      const double r = r_[i];
      box.lo = {std::min(box.lo.x, c.x - r), std::min(box.lo.y, c.y - r), std::min(box.lo.z, c.z - r)};
      box.hi = {std::max(box.hi.x, c.x + r), std::max(box.hi.y, c.y + r), std::max(box.hi.z, c.z + r)};
      cbox.lo = {std::min(cbox.lo.x, c.x), std::min(cbox.lo.y, c.y), std::min(cbox.lo.z, c.z)};
      cbox.hi = {std::max(cbox.hi.x, c.x), std::max(cbox.hi.y, c.y), std::max(cbox.hi.z, c.z)};
      if (!values.empty()) value += values[i];
    }
    nodes_[t.node].box = box;
    nodes_[t.node].value = value;
    if (t.count <= static_cast<std::uint32_t>(leaf_size)) {
      nodes_[t.node].first = t.first;
      nodes_[t.node].count = t.count;
      continue;
    }
    const double ext[3] = {cbox.hi.x - cbox.lo.x, cbox.hi.y - cbox.lo.y, cbox.hi.z - cbox.lo.z};
    const int axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : (ext[1] >= ext[2] ? 1 : 2);
    const std::uint32_t half = t.count / 2;
    auto key = [&](std::uint32_t i) { return axis == 0 ? c_[i].x : (axis == 1 ? c_[i].y : c_[i].z); };
    std::nth_element(order_.begin() + t.first, order_.begin() + t.first + half, order_.begin() + t.first + t.count,
                     [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[t.node].first = left;
    nodes_[t.node].count = 0;
    tasks.push_back({left, t.first, half});
    tasks.push_back({left + 1, t.first + half, t.count - half});
  }
}

}  // namespace sky::ref::strategy
