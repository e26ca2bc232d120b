#include "strategy_majorants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel.h"

namespace sky::ref::strategy {

double Segment::hi(double t) const { return c_hi == 0 ? hi0 : hi0 * std::exp(-c_hi * (t - t0)); }
double Segment::lo(double t) const { return c_lo == 0 ? lo0 : lo0 * std::exp(-c_lo * (t - t0)); }

GlobalMajorant::GlobalMajorant(std::shared_ptr<const Medium> medium)
    : medium_(std::move(medium)), sigma_maj_(medium_->globalSigmaTMax()) {
  if (!(sigma_maj_ >= 0) || !std::isfinite(sigma_maj_))
    throw std::invalid_argument("global majorant: the medium's globalSigmaTMax must be finite and >= 0");
}

void GlobalMajorant::segments(const Ray&, double ta, double tb, int, std::vector<Segment>& out) const {
  out.clear();
  if (!(tb > ta) || !(sigma_maj_ > 0)) return;
  Segment s;
  s.t0 = ta;
  s.t1 = tb;
  s.hi0 = sigma_maj_;
  out.push_back(s);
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
    // Amanatides-Woo DDA from the entry point.
    const double o[3] = {ray.o.x, ray.o.y, ray.o.z}, d[3] = {ray.d.x, ray.d.y, ray.d.z};
    const double lo[3] = {box_.lo.x, box_.lo.y, box_.lo.z};
    int cell[3], step[3];
    double t_next[3], t_delta[3];
    const double tm = 0.5 * (t0 + std::min(t1, t0 + 1e-6 * std::min({cell_[0], cell_[1], cell_[2]})));
    for (int a = 0; a < 3; ++a) {
      const double x = o[a] + tm * d[a];
      cell[a] = std::clamp(static_cast<int>(std::floor((x - lo[a]) / cell_[a])), 0, n_[a] - 1);
      if (d[a] > 0) {
        step[a] = 1;
        t_next[a] = (lo[a] + (cell[a] + 1) * cell_[a] - o[a]) / d[a];
        t_delta[a] = cell_[a] / d[a];
      } else if (d[a] < 0) {
        step[a] = -1;
        t_next[a] = (lo[a] + cell[a] * cell_[a] - o[a]) / d[a];
        t_delta[a] = -cell_[a] / d[a];
      } else {
        step[a] = 0;
        t_next[a] = kInf;
        t_delta[a] = kInf;
      }
    }
    double t = t0;
    while (t < t1) {
      const int a = (t_next[0] < t_next[1]) ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
      const double t_exit = std::min(t1, t_next[a]);
      const size_t idx = (static_cast<size_t>(cell[2]) * static_cast<size_t>(n_[1]) + static_cast<size_t>(cell[1])) *
                             static_cast<size_t>(n_[0]) +
                         static_cast<size_t>(cell[0]);
      if (t_exit > t && hi_[idx] > 0) {
        Segment s;
        s.t0 = t;
        s.t1 = t_exit;
        s.hi0 = hi_[idx];
        s.lo0 = lo_[idx];
        if (!out.empty() && out.back().t1 == s.t0 && out.back().hi0 == s.hi0 && out.back().lo0 == s.lo0 &&
            out.back().c_hi == 0)
          out.back().t1 = s.t1;  // merge equal neighbours: fewer segments, same process
        else
          out.push_back(s);
      }
      t = t_exit;
      cell[a] += step[a];
      if (cell[a] < 0 || cell[a] >= n_[a]) {
        // Left the grid a rounding error before t1 (the box exit): the last cell closes the ray.
        if (!out.empty() && out.back().t1 < t1 && t1 - out.back().t1 <= 1e-9 * (std::abs(t1) + cell_[a]))
          out.back().t1 = t1;
        break;
      }
      t_next[a] += t_delta[a];
    }
  });
}

}  // namespace sky::ref::strategy
