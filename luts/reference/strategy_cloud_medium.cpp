// The cloud-layer medium of strategy_media.h and its native majorant: the cloud's own bound
// (cloud_field.h: block-max weather, base-noise maximum, exact altitude range of the chord) on
// pieces of at most 250 m of the parts of the ray inside the layer shell, as the reference's
// image renderer walks them (cloud_tracking.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cloud_tracking.h"
#include "strategy_majorants.h"
#include "strategy_media.h"

namespace sky::ref::strategy {

namespace {

constexpr double kPiece = 250;  // m, the image renderer's TrackingOptions::max_piece_m

class CloudMedium;

class CloudBlockBound final : public MajorantSource {
 public:
  explicit CloudBlockBound(std::shared_ptr<const CloudMedium> m) : m_(std::move(m)) {}
  std::string name() const override { return "native"; }
  double channelSigmaT(const Vec3& p, int) const override;
  void segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const override;
  double window() const override { return 8 * kPiece; }
  size_t memoryBytes() const override;

 private:
  std::shared_ptr<const CloudMedium> m_;
};

class CloudMedium final : public UniformPhaseMedium, public std::enable_shared_from_this<CloudMedium> {
 public:
  CloudMedium(std::shared_ptr<const CloudField> f, double cx, double cy, double half)
      : UniformPhaseMedium(cloudPhaseFunction(f->params())), f_(std::move(f)) {
    if (!(half > 0)) throw std::invalid_argument("cloud medium: the structure window must have a positive size");
    const CloudParams& c = f_->params();
    const double R = c.planet_radius_m;
    // z of the layer's bottom sphere at the window's farthest corner (the sphere curves down).
    const double dx = std::abs(cx) + half, dy = std::abs(cy) + half;
    const double rb = R + c.bottom_m;
    const double z_low = std::sqrt(std::max(0.0, rb * rb - dx * dx - dy * dy)) - R;
    box_ = {{cx - half, cy - half, z_low - 1}, {cx + half, cy + half, c.top_m + 1}};
    // The bound over the whole layer: every weather block.
    global_ = c.extinction_per_m * f_->densityBound(c.bottom_m, c.top_m, 0, c.weather_period_m, 0, c.weather_period_m) *
              (1 + 1e-12);
  }
  const CloudField& field() const { return *f_; }
  std::string name() const override { return "cloud"; }
  double sigmaT(const Vec3& p) const override { return f_->sigmaT(p); }
  double sigmaS(const Vec3& p) const override { return f_->params().albedo * f_->sigmaT(p); }
  RayExtent extent(const Ray& ray) const override {
    RayExtent e;
    e.hits_surface = hitsGround(*f_, ray.o, ray.d);  // the planet blocks the sun; the ground is black
    const ShellIntervals s = shellIntervals(*f_, ray.o, ray.d);
    if (s.count == 0) {
      e.empty = !e.hits_surface;
      return e;
    }
    e.empty = false;
    e.t_in = s.t0[0];
    e.t_out = s.t1[s.count - 1];
    return e;
  }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    const double R = f_->params().planet_radius_m;
    // Altitude range: the box point nearest to the planet centre (0, 0, -R), its farthest corner.
    const Vec3 near{std::clamp(0.0, b.lo.x, b.hi.x), std::clamp(0.0, b.lo.y, b.hi.y), std::clamp(-R, b.lo.z, b.hi.z)};
    const Vec3 far{std::abs(b.lo.x) > std::abs(b.hi.x) ? b.lo.x : b.hi.x,
                   std::abs(b.lo.y) > std::abs(b.hi.y) ? b.lo.y : b.hi.y,
                   std::abs(b.lo.z + R) > std::abs(b.hi.z + R) ? b.lo.z : b.hi.z};
    const double h_lo = f_->altitude(near) - 1e-6, h_hi = f_->altitude(far) + 1e-6;
    double qx0, qy0, qx1, qy1;
    f_->cloudCoordinates(b.lo, qx0, qy0);
    f_->cloudCoordinates(b.hi, qx1, qy1);
    lo = 0;
    hi = f_->params().extinction_per_m * f_->densityBound(h_lo, h_hi, qx0, qx1, qy0, qy1) * (1 + 1e-12);
  }
  Box structureBox() const override { return box_; }
  double globalSigmaTMax() const override { return global_; }
  void supportIntervals(const Ray& ray, double ta, double tb,
                        std::vector<std::pair<double, double>>& out) const override {
    // The native majorant's pieces that can hold cloud, adjacent ones merged.
    out.clear();
    thread_local std::vector<Segment> segs;
    nativeSegments(ray, ta, tb, segs);
    for (const Segment& s : segs) {
      if (!out.empty() && out.back().second == s.t0) out.back().second = s.t1;
      else out.emplace_back(s.t0, s.t1);
    }
  }
  void nativeSegments(const Ray& ray, double ta, double tb, std::vector<Segment>& out) const {
    out.clear();
    const ShellIntervals s = shellIntervals(*f_, ray.o, ray.d, tb);
    for (int k = 0; k < s.count; ++k) {
      const double a = std::max(ta, s.t0[k]), b = std::min(tb, s.t1[k]);
      if (!(b > a)) continue;
      const double n = std::ceil((b - a) / kPiece);
      for (double i = 0; i < n; ++i) {
        const double t0 = a + (b - a) * i / n, t1 = i + 1 == n ? b : a + (b - a) * (i + 1) / n;
        const double hi = f_->majorant(ray.at(t0), ray.at(t1));
        if (hi > 0) out.push_back(Segment::constant(t0, t1, hi));
      }
    }
  }
  // The detail noise's texel (600 m / 32) is the finest structure.
  double featureLength() const override { return f_->params().detail_scale_m / 32; }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override {
    return std::make_shared<CloudBlockBound>(shared_from_this());
  }
  std::string nativeMajorantName() const override { return "cloud block bound per 250 m piece"; }
  size_t memoryBytes() const override {
    const clouds::CloudVolumes* v = f_->volumes();
    if (!v) return 0;
    return sizeof(double) * (v->base.values.size() + v->detail.values.size() + v->curl.values.size() +
                             v->weather.values.size());
  }

 private:
  std::shared_ptr<const CloudField> f_;
  Box box_;
  double global_ = 0;
};

double CloudBlockBound::channelSigmaT(const Vec3& p, int) const { return m_->sigmaT(p); }
void CloudBlockBound::segments(const Ray& ray, double ta, double tb, int, std::vector<Segment>& out) const {
  m_->nativeSegments(ray, ta, tb, out);
}
size_t CloudBlockBound::memoryBytes() const {
  // The weather block maxima (4 doubles per 4 x 4 block).
  const clouds::CloudVolumes* v = m_->field().volumes();
  return v ? 4 * sizeof(double) * static_cast<size_t>(v->weather.n / 4) * static_cast<size_t>(v->weather.n / 4) : 0;
}

}  // namespace

std::shared_ptr<const Medium> makeCloudMedium(std::shared_ptr<const CloudField> field, double cx, double cy,
                                              double half_width_m) {
  return std::make_shared<CloudMedium>(std::move(field), cx, cy, half_width_m);
}

}  // namespace sky::ref::strategy
