// The homogeneous slab of strategy_media.h: sigma_t = 1 on -tau <= z <= 0.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "strategy_majorants.h"
#include "strategy_media.h"

namespace sky::ref::strategy {

namespace {

class SlabMedium;

// The exact majorant of a homogeneous medium: sigma_hi = sigma_lo = sigma_t (every tentative
// collision is real, ratio tracking is exp(-tau) without an event).
class SlabExact final : public MajorantSource {
 public:
  explicit SlabExact(std::shared_ptr<const SlabMedium> m) : m_(std::move(m)) {}
  std::string name() const override { return "exact"; }
  double channelSigmaT(const Vec3& p, int) const override;
  void segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override { return 0; }

 private:
  std::shared_ptr<const SlabMedium> m_;
};

class SlabMedium final : public UniformPhaseMedium, public std::enable_shared_from_this<SlabMedium> {
 public:
  explicit SlabMedium(const SlabSpec& s) : UniformPhaseMedium(s.phase), s_(s) {
    if (!(s.tau > 0 && s.tau <= 1e4)) throw std::invalid_argument("slab: tau must be in (0, 1e4]");
    if (!(s.albedo >= 0 && s.albedo <= 1)) throw std::invalid_argument("slab: albedo must be in [0, 1]");
    validatePhase(s.phase);
  }
  std::string name() const override { return "slab"; }
  bool inside(const Vec3& p) const { return p.z >= -s_.tau && p.z <= 0; }
  double sigmaT(const Vec3& p) const override { return inside(p) ? 1.0 : 0.0; }
  double sigmaS(const Vec3& p) const override { return inside(p) ? s_.albedo : 0.0; }
  // [ta, tb] clipped to the slab's z range along the ray.
  bool clip(const Ray& r, double& ta, double& tb) const {
    if (r.d.z == 0) return inside(r.o) && tb > ta;
    double u = (-s_.tau - r.o.z) / r.d.z, v = -r.o.z / r.d.z;
    if (u > v) std::swap(u, v);
    ta = std::max(ta, u);
    tb = std::min(tb, v);
    return tb > ta;
  }
  RayExtent extent(const Ray& r) const override {
    RayExtent e;
    double a = 0, b = 1e3;  // a grazing ray inside the slab: 1000 optical depths (T = 0 in double)
    if (r.d.z != 0) b = kInf;
    if (!clip(r, a, b)) return e;
    e.empty = false;
    e.t_in = a;
    e.t_out = b;
    return e;
  }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    const bool overlaps = b.hi.z >= -s_.tau && b.lo.z <= 0;
    const bool within = b.lo.z >= -s_.tau && b.hi.z <= 0;
    hi = overlaps ? 1.0 : 0.0;
    lo = within ? 1.0 : 0.0;
  }
  void supportIntervals(const Ray& r, double ta, double tb,
                        std::vector<std::pair<double, double>>& out) const override {
    out.clear();
    if (clip(r, ta, tb)) out.emplace_back(ta, tb);
  }
  Box structureBox() const override { return {{-s_.window, -s_.window, -s_.tau}, {s_.window, s_.window, 0}}; }
  double globalSigmaTMax() const override { return 1; }
  double featureLength() const override { return std::min(1.0, s_.tau); }
  bool closedFormOpticalDepth(const Ray& r, double ta, double tb, double& tau) const override {
    tau = clip(r, ta, tb) ? tb - ta : 0.0;
    return true;
  }
  bool closedFormInverse(const Ray& r, double ta, double tb, double tau, double& t) const override {
    t = clip(r, ta, tb) && tau <= tb - ta ? ta + tau : kInf;
    return true;
  }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override {
    return std::make_shared<SlabExact>(shared_from_this());
  }
  std::string nativeMajorantName() const override { return "exact (homogeneous)"; }
  size_t memoryBytes() const override { return 0; }

 private:
  SlabSpec s_;
};

double SlabExact::channelSigmaT(const Vec3& p, int) const { return m_->sigmaT(p); }

void SlabExact::segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const {
  out.clear();
  if (m_->clip(ray, ta, tb)) out.push_back(Segment::constant(ta, tb, 1, 1, true));
}

}  // namespace

std::shared_ptr<const Medium> makeSlabMedium(const SlabSpec& spec) { return std::make_shared<SlabMedium>(spec); }

}  // namespace sky::ref::strategy
