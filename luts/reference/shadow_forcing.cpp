#include "shadow_forcing.h"

#include <algorithm>
#include <cmath>

namespace sky::ref {

namespace {
double dot3(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// Column table size: the pdf needs the sun's optical depth to ~10%, not more.
constexpr int kTableR = 48, kTableX = 96;
constexpr double kDeg = 3.14159265358979323846 / 180;
constexpr double kGuideBelowDip = 0.3 * kDeg;
constexpr double kGuideElevationScale = 2 * kDeg, kGuideElevationMax = 30 * kDeg;
constexpr double kGuideAzimuthScale = 20 * kDeg, kGuideAzimuthMax = 90 * kDeg;
Vec3 combine(double a, const Vec3& u, double b, const Vec3& v, double c, const Vec3& w) {
  return {a * u.x + b * v.x + c * w.x, a * u.y + b * v.y + c * w.y, a * u.z + b * v.z + c * w.z};
}
// Horizontal unit vector towards the sun's azimuth at up n, and the third axis.
void sunFrame(const Vec3& n, const Vec3& sun, Vec3& e1, Vec3& e2) {
  const double c = dot3(sun, n);
  Vec3 t{sun.x - c * n.x, sun.y - c * n.y, sun.z - c * n.z};
  double len = std::sqrt(dot3(t, t));
  if (len < 1e-9) {  // sun at the zenith or nadir: any horizontal axis
    t = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const double k = dot3(t, n);
    t = {t.x - k * n.x, t.y - k * n.y, t.z - k * n.z};
    len = std::sqrt(dot3(t, t));
  }
  e1 = {t.x / len, t.y / len, t.z / len};
  e2 = {n.y * e1.z - n.z * e1.y, n.z * e1.x - n.x * e1.z, n.x * e1.y - n.y * e1.x};
}
}  // namespace

ShadowForcing::ShadowForcing(const Atmosphere& atm, const std::vector<std::vector<double>>& sigma_t, int threads)
    : rb_(atm.bottom_radius_m), rt_(atm.top_radius_m), alpha_(atm.sun_angular_radius_rad), sigma_t_(sigma_t),
      columns_(std::make_unique<ColumnTable>(atm, kTableR, kTableX, threads)) {}

bool ShadowForcing::inUmbra(double r, double mu_s) const {
  // Horizon seen from r: cos_h = -sqrt(1 - (Rb/r)^2); the disc spans mu_s +- sin_h alpha.
  const double sin_h = rb_ / std::max(r, rb_);
  const double cos_h = -std::sqrt(std::max(1 - sin_h * sin_h, 0.0));
  return mu_s < cos_h - sin_h * alpha_;
}

double ShadowForcing::sunTransmittance(size_t l, double r, double mu_s) const {
  r = std::clamp(r, rb_, rt_);
  const double sin_h = rb_ / r;
  const double cos_h = -std::sqrt(std::max(1 - sin_h * sin_h, 0.0));
  const double half_width = sin_h * alpha_;
  const double visible = std::clamp((mu_s - cos_h + half_width) / (2 * half_width), 0.0, 1.0);
  if (visible == 0) return 0;
  double col[16];
  columns_->toTop(r, std::max(mu_s, cos_h), col);
  double tau = 0;
  for (size_t c = 0; c < sigma_t_.size(); ++c) tau += sigma_t_[c][l] * col[c];
  return visible * std::exp(-tau);
}

bool ShadowForcing::segmentLeavesUmbra(const Vec3& x, const Vec3& d, double t_end, const Vec3& sun) const {
  const Vec3 e{x.x + t_end * d.x, x.y + t_end * d.y, x.z + t_end * d.z};
  const double z_end = -dot3(e, sun);  // depth behind the terminator plane
  if (z_end <= 0) return true;
  const double z_max = std::max(z_end, -dot3(x, sun));
  const double r_umbra = rb_ - z_max * alpha_;
  // |e_perp|^2 = |e|^2 - (e.s)^2 against the narrowed umbra radius.
  return dot3(e, e) - z_end * z_end > r_umbra * r_umbra;
}

double ShadowForcing::shadowExit(const Vec3& x, const Vec3& d, const Vec3& sun, double t_max) const {
  // |p_perp|^2 = |p|^2 - (p.s)^2 = R^2 with p = x + t d: a t^2 + b t + c = 0, c < 0 inside.
  const double xs = dot3(x, sun), ds = dot3(d, sun);
  double t = t_max;
  if (ds > 0) t = std::min(t, -xs / ds);  // the terminator plane
  const double a = 1 - ds * ds, b = 2 * (dot3(x, d) - xs * ds), c = dot3(x, x) - xs * xs - rb_ * rb_;
  const double disc = b * b - 4 * a * c;
  if (a > 1e-15 && disc >= 0) {
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    const double r1 = q / a, r2 = q != 0 ? c / q : r1;
    const double t_far = std::max(r1, r2);
    if (t_far > 0) t = std::min(t, t_far);
  }
  return std::clamp(t, 0.0, t_max);
}

// Guide: elevation e = -dip + delta, delta + kGuideBelowDip ~ exponential with scale
// kGuideElevationScale (truncated at kGuideElevationMax); azimuth from the sun's ~ Cauchy with
// scale kGuideAzimuthScale truncated at +-kGuideAzimuthMax. Per solid angle the pdf is
// p(delta) p(phi) / cos(e).
double ShadowForcing::guideFloor(double r, bool ground) const {
  const double dip = std::acos(std::clamp(rb_ / std::max(r, rb_), -1.0, 1.0));
  return ground ? 0.0 : -dip - kGuideBelowDip;
}

Vec3 ShadowForcing::sampleGuide(const Vec3& n, double r, const Vec3& sun, bool ground, double u1, double u2) const {
  const double e0 = guideFloor(r, ground);
  const double span = 1 - std::exp(-kGuideElevationMax / kGuideElevationScale);
  const double e = e0 - kGuideElevationScale * std::log(1 - u1 * span);
  const double A = std::atan(kGuideAzimuthMax / kGuideAzimuthScale);
  const double phi = kGuideAzimuthScale * std::tan((2 * u2 - 1) * A);
  Vec3 e1, e2;
  sunFrame(n, sun, e1, e2);
  const double ce = std::cos(e), se = std::sin(e);
  return combine(ce * std::cos(phi), e1, ce * std::sin(phi), e2, se, n);
}

double ShadowForcing::guidePdf(const Vec3& n, double r, const Vec3& sun, bool ground, const Vec3& d) const {
  const double e0 = guideFloor(r, ground);
  const double se = std::clamp(dot3(d, n), -1.0, 1.0);
  const double e = std::asin(se), delta = e - e0;
  if (delta < 0 || delta > kGuideElevationMax) return 0;
  Vec3 e1, e2;
  sunFrame(n, sun, e1, e2);
  const double phi = std::atan2(dot3(d, e2), dot3(d, e1));
  if (std::abs(phi) > kGuideAzimuthMax) return 0;
  const double span = 1 - std::exp(-kGuideElevationMax / kGuideElevationScale);
  const double p_e = std::exp(-delta / kGuideElevationScale) / (kGuideElevationScale * span);
  const double A = std::atan(kGuideAzimuthMax / kGuideAzimuthScale);
  const double x = phi / kGuideAzimuthScale;
  const double p_phi = 1 / (2 * A * kGuideAzimuthScale * (1 + x * x));
  const double ce = std::sqrt(std::max(1 - se * se, 1e-12));
  return p_e * p_phi / ce;
}

double ForcedSegment::sample(double u_interval, double u_offset, double& pdf) const {
  const auto it = std::upper_bound(cdf.begin(), cdf.end(), u_interval);
  const size_t k = std::min(static_cast<size_t>(std::max<std::ptrdiff_t>(it - cdf.begin() - 1, 0)), t.size() - 2);
  const double dt = t[k + 1] - t[k], p_k = cdf[k + 1] - cdf[k], kap = kappa[k];
  const double x = kap * dt;
  if (std::abs(x) < 1e-6) {
    pdf = p_k / dt;
    return t[k] + u_offset * dt;
  }
  // Inverse CDF of kappa exp(-kappa s) / (1 - exp(-kappa dt)) on [0, dt] (either sign of kappa).
  const double span = -std::expm1(-x);  // 1 - exp(-kappa dt)
  const double off = std::min(-std::log1p(-u_offset * span) / kap, dt);
  pdf = p_k * kap * std::exp(-kap * off) / span;
  return t[k] + off;
}

}  // namespace sky::ref
