#include "grid_dda.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace sky::ref {

bool clipToBox(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& d, double& t0, double& t1) {
  const double oa[3] = {o.x, o.y, o.z}, da[3] = {d.x, d.y, d.z};
  const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
  for (int a = 0; a < 3; ++a) {
    if (da[a] == 0) {
      if (oa[a] < l[a] || oa[a] > h[a]) return false;
      continue;
    }
    double u = (l[a] - oa[a]) / da[a], v = (h[a] - oa[a]) / da[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t1 > t0;
}

GridDda::GridDda(const Vec3& lo, const double h[3], const int n[3], const Vec3& o, const Vec3& d, double t0,
                 double t1, double t_probe)
    : t_(t0), t1_(t1) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double oa[3] = {o.x, o.y, o.z}, da[3] = {d.x, d.y, d.z}, la[3] = {lo.x, lo.y, lo.z};
  for (int a = 0; a < 3; ++a) {
    n_[a] = n[a];
    const double x = oa[a] + t_probe * da[a];
    cell_[a] = std::clamp(static_cast<int>(std::floor((x - la[a]) / h[a])), 0, n[a] - 1);
    if (da[a] > 0) {
      step_[a] = 1;
      t_next_[a] = (la[a] + (cell_[a] + 1) * h[a] - oa[a]) / da[a];
      t_delta_[a] = h[a] / da[a];
    } else if (da[a] < 0) {
      step_[a] = -1;
      t_next_[a] = (la[a] + cell_[a] * h[a] - oa[a]) / da[a];
      t_delta_[a] = -h[a] / da[a];
    } else {
      step_[a] = 0;
      t_next_[a] = kInf;
      t_delta_[a] = kInf;
    }
  }
}

bool GridDda::next(GridCellSegment& s) {
  while (exit_axis_ < 0 && t_ < t1_) {
    const int a = (t_next_[0] < t_next_[1]) ? (t_next_[0] < t_next_[2] ? 0 : 2) : (t_next_[1] < t_next_[2] ? 1 : 2);
    const double t_exit = std::min(t1_, t_next_[a]);
    const bool crossed = t_exit > t_;
    if (crossed) {
      std::copy(cell_, cell_ + 3, s.cell);
      s.t0 = t_;
      s.t1 = t_exit;
    }
    t_ = t_exit;
    cell_[a] += step_[a];
    if (cell_[a] < 0 || cell_[a] >= n_[a]) exit_axis_ = a;
    else t_next_[a] += t_delta_[a];
    if (crossed) return true;
  }
  return false;
}

}  // namespace sky::ref
