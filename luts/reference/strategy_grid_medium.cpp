// The grid medium of strategy_media.h and its native majorant: the reference's existing coarse
// min-max grid (delta_tracking.h: 8^3 texels per cell, walked by a 3D DDA).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "delta_tracking.h"
#include "medium.h"
#include "strategy_majorants.h"
#include "strategy_media.h"

namespace sky::ref::strategy {

namespace {

class GridMedium;

class ExistingMinMaxGrid final : public MajorantSource {
 public:
  explicit ExistingMinMaxGrid(std::shared_ptr<const GridMedium> m);
  std::string name() const override { return "native"; }
  double channelSigmaT(const Vec3& p, int) const override;
  void segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override;

 private:
  std::shared_ptr<const GridMedium> m_;
  DensityProfile profile_;
  TrackedComponent tracked_;
};

class GridMedium final : public UniformPhaseMedium, public std::enable_shared_from_this<GridMedium> {
 public:
  explicit GridMedium(const GridSpec& s) : UniformPhaseMedium(s.phase), s_(s) {
    if (!s_.grid) throw std::invalid_argument("grid medium: no grid");
    const DensityGrid& g = *s_.grid;
    if (g.nx < 1 || g.ny < 1 || g.nz < 1 || g.values.size() != static_cast<size_t>(g.nx) * g.ny * g.nz)
      throw std::invalid_argument("grid medium: values must hold nx * ny * nz samples");
    if (!(g.hi.x > g.lo.x && g.hi.y > g.lo.y && g.hi.z > g.lo.z)) throw std::invalid_argument("grid medium: empty box");
    if (!(s_.sigma_scale >= 0)) throw std::invalid_argument("grid medium: sigma_scale must be >= 0");
    if (!(s_.albedo >= 0 && s_.albedo <= 1)) throw std::invalid_argument("grid medium: albedo must be in [0, 1]");
    validatePhase(s_.phase);
    for (double v : g.values)
      if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("grid medium: densities must be finite and >= 0");
    box_ = {g.lo, g.hi};
    max_ = *std::max_element(g.values.begin(), g.values.end());
    feature_ = std::min({(g.hi.x - g.lo.x) / g.nx, (g.hi.y - g.lo.y) / g.ny, (g.hi.z - g.lo.z) / g.nz});
  }
  const GridSpec& spec() const { return s_; }
  std::string name() const override { return "grid"; }
  double sigmaT(const Vec3& p) const override { return s_.sigma_scale * densityInGrid(*s_.grid, p); }
  double sigmaS(const Vec3& p) const override { return s_.albedo * sigmaT(p); }
  RayExtent extent(const Ray& ray) const override { return boxExtent(box_, ray); }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    const DensityGrid& g = *s_.grid;
    lo = hi = 0;
    if (b.hi.x < g.lo.x || b.hi.y < g.lo.y || b.hi.z < g.lo.z || b.lo.x > g.hi.x || b.lo.y > g.hi.y || b.lo.z > g.hi.z)
      return;
    int i0, i1, j0, j1, k0, k1;
    trilinearTexelRange(b.lo.x, b.hi.x, g.lo.x, g.hi.x, g.nx, i0, i1);
    trilinearTexelRange(b.lo.y, b.hi.y, g.lo.y, g.hi.y, g.ny, j0, j1);
    trilinearTexelRange(b.lo.z, b.hi.z, g.lo.z, g.hi.z, g.nz, k0, k1);
    double mx = 0, mn = 1e300;
    gridValueRange(g, i0, i1, j0, j1, k0, k1, mn, mx);
    const bool within = box_.contains(b.lo) && box_.contains(b.hi);
    hi = s_.sigma_scale * mx * (1 + 1e-12);
    lo = within ? s_.sigma_scale * mn * (1 - 1e-12) : 0.0;
  }
  Box structureBox() const override { return box_; }
  double globalSigmaTMax() const override { return s_.sigma_scale * max_ * (1 + 1e-12); }
  void supportIntervals(const Ray& ray, double ta, double tb,
                        std::vector<std::pair<double, double>>& out) const override {
    out.clear();
    if (box_.clip(ray, ta, tb)) out.emplace_back(ta, tb);
  }
  double featureLength() const override { return feature_; }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override {
    return std::make_shared<ExistingMinMaxGrid>(shared_from_this());
  }
  std::string nativeMajorantName() const override { return "existing min-max grid (8^3 texels per cell)"; }
  size_t memoryBytes() const override { return s_.grid->values.size() * sizeof(double); }

 private:
  GridSpec s_;
  Box box_;
  double max_ = 0, feature_ = 1;
};

ExistingMinMaxGrid::ExistingMinMaxGrid(std::shared_ptr<const GridMedium> m) : m_(std::move(m)) {
  profile_.kind = DensityProfile::Kind::Grid;
  profile_.grid = m_->spec().grid;
  // No shell: the radius test of the trackers must never cut the box.
  tracked_ = makeTrackedComponent(profile_, 0, 1e300);
}

double ExistingMinMaxGrid::channelSigmaT(const Vec3& p, int) const { return m_->sigmaT(p); }

void ExistingMinMaxGrid::segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const {
  thread_local std::vector<MajorantPiece> pieces;
  out.clear();
  majorantPieces(tracked_, TrackRay(ray.o, ray.d), ta, tb, pieces);
  const double s = m_->spec().sigma_scale;
  for (const MajorantPiece& p : pieces) {
    out.push_back(p.scaled(s));
    out.back().exact = false;  // equal min and max still leave the trilinear blend: checked like the rest
  }
}

size_t ExistingMinMaxGrid::memoryBytes() const {
  const DensityGrid& g = *m_->spec().grid;
  const size_t cells = static_cast<size_t>((g.nx + 7) / 8) * static_cast<size_t>((g.ny + 7) / 8) *
                       static_cast<size_t>((g.nz + 7) / 8);
  return 2 * sizeof(double) * cells;
}

}  // namespace

std::shared_ptr<const Medium> makeGridMedium(const GridSpec& spec) { return std::make_shared<GridMedium>(spec); }

}  // namespace sky::ref::strategy
