#include "strategy_medium.h"

#include <algorithm>
#include <cmath>

namespace sky::ref::strategy {

double Box::area() const {
  const double a = hi.x - lo.x, b = hi.y - lo.y, c = hi.z - lo.z;
  return 2 * (a * b + b * c + c * a);
}

bool Box::clip(const Ray& r, double& t0, double& t1) const {
  const double o[3] = {r.o.x, r.o.y, r.o.z}, d[3] = {r.d.x, r.d.y, r.d.z};
  const double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (o[a] < l[a] || o[a] > h[a]) return false;
      continue;
    }
    double u = (l[a] - o[a]) / d[a], v = (h[a] - o[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  return t1 > t0;
}

void TrackStats::merge(const TrackStats& o) {
  tentative += o.tentative;
  evaluations += o.evaluations;
  violations += o.violations;
  worst_ratio = std::max(worst_ratio, o.worst_ratio);
}

Vec3 Medium::surfaceNormal(const Vec3&) const { return {0, 0, 1}; }

void Medium::supportIntervals(const Ray&, double ta, double tb, std::vector<std::pair<double, double>>& out) const {
  out.clear();
  if (tb > ta) out.emplace_back(ta, tb);
}

void Medium::quadraturePieces(const Ray& ray, double ta, double tb, std::vector<std::pair<double, double>>& out) const {
  std::vector<std::pair<double, double>> support;
  supportIntervals(ray, ta, tb, support);
  out.clear();
  const double len = featureLength();
  for (const auto& [sa, sb] : support) {
    const double n = std::max(1.0, std::ceil((sb - sa) / len));
    for (double i = 0; i < n; ++i) {
      const double a = sa + (sb - sa) * i / n, b = (i + 1 == n) ? sb : sa + (sb - sa) * (i + 1) / n;
      if (b > a) out.emplace_back(a, b);
    }
  }
}

}  // namespace sky::ref::strategy
