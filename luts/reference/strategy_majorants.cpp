#include "strategy_majorants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grid_dda.h"
#include "parallel.h"

namespace sky::ref::strategy {

void appendConstantSegment(std::vector<Segment>& out, double t0, double t1, double hi, double lo) {
  if (!out.empty() && out.back().t1 == t0 && out.back().hi0 == hi && out.back().lo0 == lo && out.back().c_hi == 0)
    out.back().t1 = t1;
  else
    out.push_back(Segment::constant(t0, t1, hi, lo));
}

GlobalMajorant::GlobalMajorant(std::shared_ptr<const Medium> medium)
    : medium_(std::move(medium)), sigma_maj_(medium_->globalSigmaTMax()) {
  if (!(sigma_maj_ >= 0) || !std::isfinite(sigma_maj_))
    throw std::invalid_argument("global majorant: the medium's globalSigmaTMax must be finite and >= 0");
}

void GlobalMajorant::segments(const Ray&, double ta, double tb, int, std::vector<Segment>& out) const {
  out.clear();
  if (tb > ta && sigma_maj_ > 0) out.push_back(Segment::constant(ta, tb, sigma_maj_));
}

MinMaxGridMajorant::MinMaxGridMajorant(std::shared_ptr<const Medium> medium, int cells_longest_axis, int threads)
    : medium_(std::move(medium)), box_(medium_->structureBox()), global_(medium_->globalSigmaTMax()) {
  if (cells_longest_axis < 1 || cells_longest_axis > 1024)
    throw std::invalid_argument("min-max grid: cells along the longest axis must be in [1, 1024]");
  const double ext[3] = {box_.hi.x - box_.lo.x, box_.hi.y - box_.lo.y, box_.hi.z - box_.lo.z};
  const double longest = std::max({ext[0], ext[1], ext[2]});
  if (!(longest > 0)) throw std::invalid_argument("min-max grid: the medium's structure box is empty");
  for (int a = 0; a < 3; ++a) {
    n_[a] = std::max(1, static_cast<int>(std::lround(cells_longest_axis * ext[a] / longest)));
    cell_[a] = ext[a] / n_[a];
  }
  const size_t count = static_cast<size_t>(n_[0]) * static_cast<size_t>(n_[1]) * static_cast<size_t>(n_[2]);
  hi_.assign(count, 0.0);
  lo_.assign(count, 0.0);
  parallelFor(count, threads, [&](size_t idx) {
    const size_t i = idx % static_cast<size_t>(n_[0]);
    const size_t j = (idx / static_cast<size_t>(n_[0])) % static_cast<size_t>(n_[1]);
    const size_t k = idx / (static_cast<size_t>(n_[0]) * static_cast<size_t>(n_[1]));
    Box c;
    c.lo = {box_.lo.x + cell_[0] * static_cast<double>(i), box_.lo.y + cell_[1] * static_cast<double>(j),
            box_.lo.z + cell_[2] * static_cast<double>(k)};
    c.hi = {i + 1 == static_cast<size_t>(n_[0]) ? box_.hi.x : c.lo.x + cell_[0],
            j + 1 == static_cast<size_t>(n_[1]) ? box_.hi.y : c.lo.y + cell_[1],
            k + 1 == static_cast<size_t>(n_[2]) ? box_.hi.z : c.lo.z + cell_[2]};
    medium_->sigmaTBounds(c, lo_[idx], hi_[idx]);
  });
}

void MinMaxGridMajorant::segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const {
  segmentsWithFallback(box_, ray, ta, tb, global_, out, [&](double t0, double t1) {
    // The cells from the entry point, the first one found half a 1e-6 of the smallest cell past it.
    const double tm = 0.5 * (t0 + std::min(t1, t0 + 1e-6 * std::min({cell_[0], cell_[1], cell_[2]})));
    GridDda dda(box_.lo, cell_, n_, ray.o, ray.d, t0, t1, tm);
    GridCellSegment c;
    while (dda.next(c)) {
      const size_t idx = (static_cast<size_t>(c.cell[2]) * static_cast<size_t>(n_[1]) + static_cast<size_t>(c.cell[1])) *
                             static_cast<size_t>(n_[0]) +
                         static_cast<size_t>(c.cell[0]);
      if (hi_[idx] > 0) appendConstantSegment(out, c.t0, c.t1, hi_[idx], lo_[idx]);
    }
    // Left the grid a rounding error before t1 (the box exit): the last cell closes the ray.
    const int a = dda.exitAxis();
    if (a >= 0 && !out.empty() && out.back().t1 < t1 && t1 - out.back().t1 <= 1e-9 * (std::abs(t1) + cell_[a]))
      out.back().t1 = t1;
  });
}

}  // namespace sky::ref::strategy
