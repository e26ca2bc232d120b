#pragma once
// A ray through a regular grid of axis-aligned cells: the part of the ray inside the grid's box
// (slab method) and the cells it crosses in order (Amanatides & Woo 1987, "A fast voxel
// traversal algorithm for ray tracing"). The min-max grid majorants (delta_tracking.h, the 8^3
// coarse grid of a DensityGrid; strategy_majorants.h, the strategies' n^3 grid) walk it.
#include "atmosphere.h"

namespace sky::ref {

// Intersects [t0, t1] with the parameters of o + t d inside the closed box [lo, hi] (slab
// method: per axis with d_a != 0, t in [(lo_a - o_a) / d_a, (hi_a - o_a) / d_a], sorted; with
// d_a = 0 the ray is inside or outside the slab for every t). False if the result is empty.
bool clipToBox(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& d, double& t0, double& t1);

struct GridCellSegment {
  int cell[3] = {0, 0, 0};  // cell index along x, y, z
  double t0 = 0, t1 = 0;    // the ray's parameters inside the cell, t0 < t1
};

// The cells of a grid of n[a] cells of size h[a] from the corner lo, crossed by o + t d over
// [t0, t1] (already clipped to the grid's box). Per axis a with d_a != 0 the ray crosses the
// next cell face at
//   t_next,a = (lo_a + (i_a + 1) h_a - o_a) / d_a  (d_a > 0),  (lo_a + i_a h_a - o_a) / d_a  (d_a < 0),
// and the faces after it every t_delta,a = h_a / |d_a|; the smallest t_next is where it leaves
// the current cell, and i_a steps by sign(d_a) there. The first cell is the one holding
// o + t_probe d (clamped into the grid): the caller picks t_probe a little past t0, because the
// entry point lies on a face and may round into the neighbouring cell.
class GridDda {
 public:
  GridDda(const Vec3& lo, const double h[3], const int n[3], const Vec3& o, const Vec3& d, double t0, double t1,
          double t_probe);
  // The next cell crossed for a positive length (zero-length crossings at edges and corners are
  // skipped); false once t1 is reached or the walk has left the grid.
  bool next(GridCellSegment& s);
  // -1, or the axis across which the last step left the grid (rounding can make that happen a
  // hair before t1 at the box's exit face); valid after next() returned false.
  int exitAxis() const { return exit_axis_; }

 private:
  int n_[3], cell_[3], step_[3];
  double t_next_[3], t_delta_[3];
  double t_, t1_;
  int exit_axis_ = -1;
};

}  // namespace sky::ref
