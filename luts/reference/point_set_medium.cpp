#include "point_set_medium.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "parallel.h"
#include "strategy_majorants.h"

namespace sky::ref::strategy {

double wendlandC2(double q) {
  if (!(q < 1)) return 0;
  const double a = 1 - q, a2 = a * a;
  return 21 / (2 * std::numbers::pi) * a2 * a2 * (1 + 4 * q);
}

namespace {

double distToBox(const Vec3& c, const Box& b) {
  const double dx = std::max({b.lo.x - c.x, 0.0, c.x - b.hi.x});
  const double dy = std::max({b.lo.y - c.y, 0.0, c.y - b.hi.y});
  const double dz = std::max({b.lo.z - c.z, 0.0, c.z - b.hi.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
double farthestInBox(const Vec3& c, const Box& b) {
  const double dx = std::max(std::abs(c.x - b.lo.x), std::abs(c.x - b.hi.x));
  const double dy = std::max(std::abs(c.y - b.lo.y), std::abs(c.y - b.hi.y));
  const double dz = std::max(std::abs(c.z - b.lo.z), std::abs(c.z - b.hi.z));
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}
bool overlaps(const Box& a, const Box& b) {
  return a.lo.x <= b.hi.x && a.hi.x >= b.lo.x && a.lo.y <= b.hi.y && a.hi.y >= b.lo.y && a.lo.z <= b.hi.z &&
         a.hi.z >= b.lo.z;
}

class ParticleChords;

class PointSetMedium final : public UniformPhaseMedium, public std::enable_shared_from_this<PointSetMedium> {
 public:
  explicit PointSetMedium(const PointSetSpec& s) : UniformPhaseMedium(s.phase), s_(s) {
    if (s_.particles.empty()) throw std::invalid_argument("point-set medium: no particles");
    if (!(s_.sigma_scale >= 0)) throw std::invalid_argument("point-set medium: sigma_scale must be >= 0");
    if (!(s_.albedo >= 0 && s_.albedo <= 1)) throw std::invalid_argument("point-set medium: albedo must be in [0, 1]");
    validatePhase(s_.phase);
    std::vector<Vec3> c;
    std::vector<double> r, v;
    min_h_ = kInf;
    for (const Particle& p : s_.particles) {
      if (!(p.h > 0) || !(p.m >= 0) || !std::isfinite(p.m))
        throw std::invalid_argument("point-set medium: particles need h > 0 and a finite mass >= 0");
      c.push_back(p.c);
      r.push_back(p.h);
      v.push_back(s_.sigma_scale * p.m * wendlandC2(0) / (p.h * p.h * p.h));
      min_h_ = std::min(min_h_, p.h);
    }
    bvh_.build(c, r, v, 8);
    box_ = bvh_.nodes()[0].box;
    // A global bound: the largest box bound over a 32^3 partition of the support.
    const int n = 32;
    std::vector<double> cell_max(static_cast<size_t>(n) * n * n, 0.0);
    const double ex = (box_.hi.x - box_.lo.x) / n, ey = (box_.hi.y - box_.lo.y) / n, ez = (box_.hi.z - box_.lo.z) / n;
    parallelFor(cell_max.size(), 0, [&](size_t idx) {
      const double i = static_cast<double>(idx % n), j = static_cast<double>((idx / n) % n),
                   k = static_cast<double>(idx / (static_cast<size_t>(n) * n));
      const Box b{{box_.lo.x + i * ex, box_.lo.y + j * ey, box_.lo.z + k * ez},
                  {box_.lo.x + (i + 1) * ex, box_.lo.y + (j + 1) * ey, box_.lo.z + (k + 1) * ez}};
      double lo = 0;
      sigmaTBounds(b, lo, cell_max[idx]);
    });
    global_ = *std::max_element(cell_max.begin(), cell_max.end());
  }
  const SphereBvh& bvh() const { return bvh_; }
  const PointSetSpec& spec() const { return s_; }
  double particleValue(std::uint32_t i, double q) const {
    const Particle& p = s_.particles[i];
    return s_.sigma_scale * p.m * wendlandC2(q) / (p.h * p.h * p.h);
  }

  std::string name() const override { return "points"; }
  double sigmaT(const Vec3& x) const override {
    double s = 0;
    bvh_.forEachContaining(x, [&](std::uint32_t i) {
      const Particle& p = s_.particles[i];
      const double dx = x.x - p.c.x, dy = x.y - p.c.y, dz = x.z - p.c.z;
      s += particleValue(i, std::sqrt(dx * dx + dy * dy + dz * dz) / p.h);
    });
    return s;
  }
  double sigmaS(const Vec3& x) const override { return s_.albedo * sigmaT(x); }
  RayExtent extent(const Ray& ray) const override { return boxExtent(box_, ray); }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    lo = hi = 0;
    const auto& nodes = bvh_.nodes();
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const SphereBvh::Node& n = nodes[stack[--top]];
      if (!overlaps(n.box, b)) continue;
      if (n.count == 0) {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
        continue;
      }
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        const std::uint32_t i = bvh_.order()[k];
        const Particle& p = s_.particles[i];
        const double d = distToBox(p.c, b);
        if (d >= p.h) continue;
        hi += particleValue(i, d / p.h);
        const double f = farthestInBox(p.c, b);
        if (f < p.h) lo += particleValue(i, f / p.h);
      }
    }
    hi *= 1 + 1e-12;
    lo *= 1 - 1e-12;
  }
  Box structureBox() const override { return box_; }
  double globalSigmaTMax() const override { return global_; }
  void supportIntervals(const Ray& ray, double ta, double tb,
                        std::vector<std::pair<double, double>>& out) const override {
    out.clear();
    if (box_.clip(ray, ta, tb)) out.emplace_back(ta, tb);
  }
  double featureLength() const override { return 0.5 * min_h_; }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override;
  std::string nativeMajorantName() const override { return "BVH particle chords (sweep of kernel maxima)"; }
  size_t memoryBytes() const override { return s_.particles.size() * sizeof(Particle) + bvh_.memoryBytes(); }

 private:
  PointSetSpec s_;
  SphereBvh bvh_;
  Box box_;
  double global_ = 0, min_h_ = 1;
};

class ParticleChords final : public MajorantSource {
 public:
  explicit ParticleChords(std::shared_ptr<const PointSetMedium> m) : m_(std::move(m)) {}
  std::string name() const override { return "native"; }
  double channelSigmaT(const Vec3& p, int) const override { return m_->sigmaT(p); }
  size_t memoryBytes() const override { return m_->bvh().memoryBytes(); }
  void segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const override {
    out.clear();
    thread_local std::vector<std::pair<double, double>> events;  // (t, +-value)
    events.clear();
    m_->bvh().forEachCrossed(ray, ta, tb, [&](std::uint32_t i, double a, double b, double d2) {
      const double h = m_->spec().particles[i].h;
      const double v = m_->particleValue(i, std::sqrt(d2) / h);
      if (v > 0) {
        events.emplace_back(a, v);
        events.emplace_back(b, -v);
      }
    });
    std::sort(events.begin(), events.end());
    double sum = 0, largest = 0;
    for (size_t k = 0; k < events.size(); ++k) {
      sum += events[k].second;
      largest = std::max(largest, sum);
      const double t0 = events[k].first, t1 = k + 1 < events.size() ? events[k + 1].first : t0;
      // Rounding of the running sum: never below the largest partial sum's 1e-12.
      const double hi = std::max(sum, 0.0) + 1e-12 * largest;
      if (t1 > t0 && sum > 1e-15 * largest) out.push_back(Segment::constant(t0, t1, hi));
    }
  }

 private:
  std::shared_ptr<const PointSetMedium> m_;
};

std::shared_ptr<const MajorantSource> PointSetMedium::nativeMajorant() const {
  return std::make_shared<ParticleChords>(shared_from_this());
}

}  // namespace

std::shared_ptr<const Medium> makePointSetMedium(const PointSetSpec& spec) {
  return std::make_shared<PointSetMedium>(spec);
}

double pointSetDensityBruteForce(const std::vector<Particle>& particles, const Vec3& x) {
  double s = 0;
  for (const Particle& p : particles) {
    const double dx = x.x - p.c.x, dy = x.y - p.c.y, dz = x.z - p.c.z;
    s += p.m * wendlandC2(std::sqrt(dx * dx + dy * dy + dz * dz) / p.h) / (p.h * p.h * p.h);
  }
  return s;
}

std::vector<Particle> fitPointSet(const std::function<double(const Vec3&)>& f, const Box& box, const PointSetFit& fit) {
  if (!(fit.spacing_m > 0) || !(fit.kappa >= 1 && fit.kappa <= 4))
    throw std::invalid_argument("fitPointSet: spacing must be > 0 and kappa in [1, 4]");
  const double s = fit.spacing_m;
  const int nx = std::max(1, static_cast<int>(std::ceil((box.hi.x - box.lo.x) / s)));
  const int ny = std::max(1, static_cast<int>(std::ceil((box.hi.y - box.lo.y) / s)));
  const int nz = std::max(1, static_cast<int>(std::ceil((box.hi.z - box.lo.z) / s)));
  const size_t count = static_cast<size_t>(nx) * ny * nz;
  if (count > 50000000) throw std::invalid_argument("fitPointSet: more than 5e7 lattice points");
  std::vector<Particle> lattice(count);
  parallelFor(count, fit.threads, [&](size_t idx) {
    const double i = static_cast<double>(idx % static_cast<size_t>(nx));
    const double j = static_cast<double>((idx / static_cast<size_t>(nx)) % static_cast<size_t>(ny));
    const double k = static_cast<double>(idx / (static_cast<size_t>(nx) * static_cast<size_t>(ny)));
    Particle& p = lattice[idx];
    p.c = {box.lo.x + (i + 0.5) * s, box.lo.y + (j + 0.5) * s, box.lo.z + (k + 0.5) * s};
    p.h = fit.kappa * s;
    p.m = f(p.c) * s * s * s;
  });
  std::vector<Particle> kept;
  for (size_t i = 0; i < count; ++i)
    if (lattice[i].m > 0) kept.push_back(lattice[i]);
  if (kept.empty()) throw std::invalid_argument("fitPointSet: the density is 0 at every lattice point");
  return kept;
}

}  // namespace sky::ref::strategy
