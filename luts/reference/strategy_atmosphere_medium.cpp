// The atmosphere medium of strategy_media.h at one wavelength, and its native majorant: the
// per-component analytic envelopes of delta_tracking.h (tangent line / chord of the convex r(t)
// for exponential profiles, breakpoint-aligned pieces for layers, exact for constants).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "delta_tracking.h"
#include "geometry.h"
#include "medium.h"
#include "strategy_majorants.h"
#include "strategy_media.h"
#include "view_ray.h"

namespace sky::ref::strategy {

namespace {

double len(const Vec3& p) { return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z); }

// Largest and smallest value of a profile over the altitude range [h0, h1] (within the shell).
void profileRange(const DensityProfile& p, double h0, double h1, double& lo, double& hi) {
  switch (p.kind) {
    case DensityProfile::Kind::Constant:
      lo = hi = 1;
      return;
    case DensityProfile::Kind::Exponential:
      hi = std::exp(-h0 / p.scale_height_m);
      lo = std::exp(-h1 / p.scale_height_m);
      return;
    case DensityProfile::Kind::Layers: {
      // Piecewise linear: extremes at the ends or at breakpoints inside.
      hi = std::max(densityAtAltitude(p, h0), densityAtAltitude(p, h1));
      lo = std::min(densityAtAltitude(p, h0), densityAtAltitude(p, h1));
      for (double a : p.layer_altitude_m)
        if (a > h0 && a < h1) {
          hi = std::max(hi, densityAtAltitude(p, a));
          lo = std::min(lo, densityAtAltitude(p, a));
        }
      // Just outside [front, back] the profile is 0, and densityAtAltitude is 0 there already.
      return;
    }
    case DensityProfile::Kind::Grid:
      break;
  }
  throw std::invalid_argument("atmosphere medium: grid profiles are not spherically symmetric");
}

class AtmosphereMedium;

class AtmosphereEnvelopes final : public MajorantSource {
 public:
  explicit AtmosphereEnvelopes(std::shared_ptr<const AtmosphereMedium> m);
  std::string name() const override { return "native"; }
  int channels() const override { return static_cast<int>(tracked_.size()); }
  double channelSigmaT(const Vec3& p, int c) const override;
  void segments(const Ray& ray, double ta, double tb, int channel, std::vector<Segment>& out) const override;
  size_t memoryBytes() const override { return 0; }

 private:
  std::shared_ptr<const AtmosphereMedium> m_;
  std::vector<TrackedComponent> tracked_;
};

class AtmosphereMedium final : public Medium, public std::enable_shared_from_this<AtmosphereMedium> {
 public:
  AtmosphereMedium(const Atmosphere& atm, size_t l) : atm_(atm) {
    if (l >= atm_.wavelengths_nm.size()) throw std::invalid_argument("atmosphere medium: wavelength index out of range");
    if (!isSphericallySymmetric(atm_)) throw std::invalid_argument("atmosphere medium: grid components are not supported");
    rb_ = atm_.bottom_radius_m;
    rt_ = atm_.top_radius_m;
    albedo_ = atm_.ground_albedo.at(l);
    for (const Component& c : atm_.components) {
      sigma_t_.push_back(c.sigma_a.at(l) + c.sigma_s.at(l));
      sigma_s_.push_back(c.sigma_s.at(l));
      validatePhase(c.phase);
    }
    levels_ = altitudeLevels(atm_, 0.5, 4000);
    feature_ = 1e30;
    for (const Component& c : atm_.components)
      if (c.density.kind == DensityProfile::Kind::Exponential) feature_ = std::min(feature_, c.density.scale_height_m);
    if (feature_ > 1e29) feature_ = 1000;
    double lo = 0;
    sigmaTBounds({{-rt_, -rt_, -rt_}, {rt_, rt_, rt_}}, lo, global_);
  }
  const Atmosphere& atmosphere() const { return atm_; }
  double componentSigmaT(size_t c) const { return sigma_t_[c]; }
  double bottom() const { return rb_; }
  double top() const { return rt_; }

  std::string name() const override { return "atmosphere"; }
  void densities(const Vec3& p, double* rho) const { componentDensitiesAtRadius(atm_, len(p), rho); }
  double sigmaT(const Vec3& p) const override {
    double rho[16], s = 0;
    densities(p, rho);
    for (size_t c = 0; c < sigma_t_.size(); ++c) s += rho[c] * sigma_t_[c];
    return s;
  }
  double sigmaS(const Vec3& p) const override {
    double rho[16], s = 0;
    densities(p, rho);
    for (size_t c = 0; c < sigma_s_.size(); ++c) s += rho[c] * sigma_s_[c];
    return s;
  }
  double phase(const Vec3& p, double cos_theta) const override {
    double rho[16], num = 0, den = 0;
    densities(p, rho);
    for (size_t c = 0; c < sigma_s_.size(); ++c) {
      const double b = rho[c] * sigma_s_[c];
      if (b <= 0) continue;
      num += b * evalPhase(atm_.components[c].phase, cos_theta);
      den += b;
    }
    return den > 0 ? num / den : 0.0;
  }
  double samplePhaseCos(const Vec3& p, Rng& rng) const override {
    // The component by sigma_s, then its phase function: the pdf is the mixture.
    double rho[16], total = 0;
    densities(p, rho);
    for (size_t c = 0; c < sigma_s_.size(); ++c) total += rho[c] * sigma_s_[c];
    double u = rng.uniform() * total;
    size_t pick = 0;
    for (size_t c = 0; c < sigma_s_.size(); ++c) {
      const double b = rho[c] * sigma_s_[c];
      if (b > 0) pick = c;
      if (u < b) break;
      u -= b;
    }
    const double u1 = rng.uniform();
    return sky::ref::samplePhaseCos(atm_.components[pick].phase, u1, rng.uniform());
  }
  RayExtent extent(const Ray& ray) const override {
    RayExtent e;
    const double r = len(ray.o);
    const double mu = std::clamp((ray.o.x * ray.d.x + ray.o.y * ray.d.y + ray.o.z * ray.d.z) / r, -1.0, 1.0);
    double t_entry = 0, r_entry = 0, mu_entry = 0;
    if (!enterAtmosphere(std::max(r, rb_), mu, rt_, t_entry, r_entry, mu_entry)) return e;
    e.empty = false;
    e.t_in = t_entry;
    e.hits_surface = rayHitsGround(r_entry, mu_entry, rb_);
    e.t_out = t_entry + (e.hits_surface ? distanceToGround(r_entry, mu_entry, rb_) : distanceToTop(r_entry, mu_entry, rt_));
    if (!(e.t_out > e.t_in)) e.empty = !e.hits_surface;
    return e;
  }
  double surfaceAlbedo() const override { return albedo_; }
  Vec3 surfaceNormal(const Vec3& p) const override {
    const double l = len(p);
    return {p.x / l, p.y / l, p.z / l};
  }
  Vec3 onSurface(const Vec3& p) const override {
    const double s = rb_ / len(p);
    return {p.x * s, p.y * s, p.z * s};
  }
  void sigmaTBounds(const Box& b, double& lo, double& hi) const override {
    // Radius range of the box: its point nearest to the centre, its farthest corner.
    const Vec3 near{std::clamp(0.0, b.lo.x, b.hi.x), std::clamp(0.0, b.lo.y, b.hi.y), std::clamp(0.0, b.lo.z, b.hi.z)};
    const Vec3 far{std::max(std::abs(b.lo.x), std::abs(b.hi.x)), std::max(std::abs(b.lo.y), std::abs(b.hi.y)),
                   std::max(std::abs(b.lo.z), std::abs(b.hi.z))};
    const double r0 = len(near) * (1 - 1e-12), r1 = len(far) * (1 + 1e-12);
    lo = hi = 0;
    if (r0 > rt_ || r1 < rb_) return;
    const bool within = r0 >= rb_ && r1 <= rt_;
    const double h0 = std::max(r0, rb_) - rb_, h1 = std::min(r1, rt_) - rb_;
    for (size_t c = 0; c < sigma_t_.size(); ++c) {
      double plo = 0, phi = 0;
      profileRange(atm_.components[c].density, h0, h1, plo, phi);
      hi += sigma_t_[c] * phi * (1 + 1e-12);
      if (within) lo += sigma_t_[c] * plo * (1 - 1e-12);
    }
  }
  Box structureBox() const override { return {{-rt_, -rt_, -rt_}, {rt_, rt_, rt_}}; }
  double globalSigmaTMax() const override { return global_; }
  void quadraturePieces(const Ray& ray, double ta, double tb,
                        std::vector<std::pair<double, double>>& out) const override {
    out.clear();
    if (!(tb > ta)) return;
    const Vec3 x = ray.at(ta);
    const double r = len(x);
    const double mu = std::clamp((x.x * ray.d.x + x.y * ray.d.y + x.z * ray.d.z) / r, -1.0, 1.0);
    const std::vector<double> b = rayBreakpoints(r, mu, tb - ta, rb_, levels_, 20000);
    for (size_t i = 0; i + 1 < b.size(); ++i) out.emplace_back(ta + b[i], ta + b[i + 1]);
  }
  double featureLength() const override { return feature_; }
  std::shared_ptr<const MajorantSource> nativeMajorant() const override {
    return std::make_shared<AtmosphereEnvelopes>(shared_from_this());
  }
  std::string nativeMajorantName() const override { return "analytic envelopes per component"; }
  size_t memoryBytes() const override { return 0; }

 private:
  Atmosphere atm_;
  double rb_ = 0, rt_ = 0, albedo_ = 0, global_ = 0, feature_ = 1000;
  std::vector<double> sigma_t_, sigma_s_, levels_;
};

AtmosphereEnvelopes::AtmosphereEnvelopes(std::shared_ptr<const AtmosphereMedium> m) : m_(std::move(m)) {
  for (const Component& c : m_->atmosphere().components)
    tracked_.push_back(makeTrackedComponent(c.density, m_->bottom(), m_->top()));
}

double AtmosphereEnvelopes::channelSigmaT(const Vec3& p, int c) const {
  const double r = len(p);
  if (r < m_->bottom() * (1 - 1e-12) || r > m_->top()) return 0;
  return m_->componentSigmaT(static_cast<size_t>(c)) *
         densityAtAltitude(m_->atmosphere().components[static_cast<size_t>(c)].density, r - m_->bottom());
}

void AtmosphereEnvelopes::segments(const Ray& ray, double ta, double tb, int c, std::vector<Segment>& out) const {
  thread_local std::vector<MajorantPiece> pieces;
  out.clear();
  majorantPieces(tracked_[static_cast<size_t>(c)], TrackRay(ray.o, ray.d), ta, tb, pieces);
  const double s = m_->componentSigmaT(static_cast<size_t>(c));
  if (!(s > 0)) return;
  for (const MajorantPiece& p : pieces) out.push_back(p.scaled(s));
}

}  // namespace

std::shared_ptr<const Medium> makeAtmosphereMedium(const Atmosphere& atm, size_t wavelength_index) {
  if (atm.components.size() > 16) throw std::invalid_argument("atmosphere medium: at most 16 components");
  return std::make_shared<AtmosphereMedium>(atm, wavelength_index);
}

}  // namespace sky::ref::strategy
