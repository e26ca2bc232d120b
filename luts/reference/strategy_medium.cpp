#include "strategy_medium.h"

#include <algorithm>
#include <cmath>

#include "grid_dda.h"
#include "phase.h"

namespace sky::ref::strategy {

double Box::area() const {
  const double a = hi.x - lo.x, b = hi.y - lo.y, c = hi.z - lo.z;
  return 2 * (a * b + b * c + c * a);
}

bool Box::clip(const Ray& r, double& t0, double& t1) const { return clipToBox(lo, hi, r.o, r.d, t0, t1); }

void TrackStats::merge(const TrackStats& o) {
  tentative += o.tentative;
  evaluations += o.evaluations;
  violations += o.violations;
  worst_ratio = std::max(worst_ratio, o.worst_ratio);
}

double UniformPhaseMedium::phase(const Vec3&, double cos_theta) const { return evalPhase(phase_, cos_theta); }

double UniformPhaseMedium::samplePhaseCos(const Vec3&, Rng& rng) const {
  const double u1 = rng.uniform();  // drawn first: the order of the two uniforms is fixed
  return sky::ref::samplePhaseCos(phase_, u1, rng.uniform());
}

RayExtent boxExtent(const Box& box, const Ray& ray) {
  RayExtent e;
  double a = 0, b = kInf;
  if (!box.clip(ray, a, b)) return e;
  e.empty = false;
  e.t_in = a;
  e.t_out = b;
  return e;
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
