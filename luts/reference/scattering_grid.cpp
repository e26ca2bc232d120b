#include "scattering_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sky::ref {

namespace {
constexpr double kHalfPi = std::numbers::pi / 2;
constexpr double kDeg = std::numbers::pi / 180;

void split(double f, size_t n, size_t& i0, double& u) {
  const double c = std::clamp(f, 0.0, static_cast<double>(n - 1));
  i0 = std::min(static_cast<size_t>(c), n >= 2 ? n - 2 : 0);
  u = n >= 2 ? c - static_cast<double>(i0) : 0.0;
}
}  // namespace

namespace {
// Fractional node coordinates as functions of a cosine in [-1, 1], tabulated (kTableSize
// intervals, linear): the solver's inner loop asks for them ~1e8 times per order. The functions
// are smooth inside |c| < 0.99 (table error < 1e-7 of a cell); nearer +-1 they have a square-root
// slope, so there they are computed directly.
constexpr size_t kTableSize = 8192;
constexpr double kTableLimit = 0.99;
double fromTable(const std::vector<double>& t, double c) {
  const double s = (c + 1) * 0.5 * static_cast<double>(kTableSize);
  const size_t i = std::min(static_cast<size_t>(s), kTableSize - 1);
  const double u = s - static_cast<double>(i);
  return t[i] + u * (t[i + 1] - t[i]);
}
}  // namespace

ScatteringGrid::ScatteringGrid(double rb, double rt, const GridResolution& res)
    : rb_(rb), rt_(rt), H_(std::sqrt(rt * rt - rb * rb)),
      nr_(static_cast<size_t>(res.n_r)), ns_(static_cast<size_t>(res.n_mu_s)),
      kh_(static_cast<size_t>(res.n_mu_half)), np_(static_cast<size_t>(res.n_phi)),
      distance_share_(res.mu_distance_share) {
  if (res.n_r < 2 || res.n_mu_s < 2 || res.n_mu_half < 2 || res.n_phi < 2)
    throw std::invalid_argument("scattering grid: every resolution must be >= 2");
  for (size_t i = 0; i < nr_; ++i) {
    const double rho = H_ * static_cast<double>(i) / static_cast<double>(nr_ - 1);
    r_.push_back(i + 1 == nr_ ? rt : std::sqrt(rb * rb + rho * rho));
  }
  e_min_ = std::max(-std::asin(H_ / rt) - 20.0 * kDeg, -1.5);
  e_knee_ = std::clamp(res.twilight_knee_deg * kDeg, e_min_ + 1e-3, kHalfPi - 1e-3);
  knee_ = std::clamp(std::round(res.twilight_node_share * static_cast<double>(ns_ - 1)), 1.0,
                     static_cast<double>(ns_) - 2.0);
  if (ns_ < 3) knee_ = 1.0;
  // The day piece's exponent makes its first step the twilight spacing (continuous spacing).
  const double spacing = (e_knee_ - e_min_) / knee_, day_nodes = static_cast<double>(ns_ - 1) - knee_;
  power_ = day_nodes > 1 ? std::max(1.0, std::log((kHalfPi - e_knee_) / spacing) / std::log(day_nodes)) : 1.0;
  for (size_t j = 0; j < ns_; ++j)
    mu_s_.push_back(j + 1 == ns_ ? 1.0 : std::sin(elevationOfIndex(static_cast<double>(j))));
  for (size_t l = 0; l < np_; ++l)
    phi_.push_back(std::numbers::pi * static_cast<double>(l) / static_cast<double>(np_ - 1));
  for (size_t i = 0; i < nr_; ++i)
    for (size_t k = 0; k < 2 * kh_; ++k) mu_node_.push_back(mu(r_[i], k));
  for (size_t i = 0; i <= kTableSize; ++i) {
    const double c = -1 + 2 * static_cast<double>(i) / static_cast<double>(kTableSize);
    mus_table_.push_back(muSCoordinate(c));
    phi_table_.push_back(phiCoordinate(c));
  }
}

double ScatteringGrid::horizonMu(double r) const {
  if (r <= rb_) return 0.0;
  return -std::sqrt((r - rb_) * (r + rb_)) / r;
}

// x of a direction = s x_distance + (1 - s) x_angle (s = GridResolution::mu_distance_share), where x_distance
// is Bruneton's normalised distance to the boundary (dense at the horizon) and x_angle the angle
// from the zenith (sky half) or nadir (ground half) over the angle to the horizon. Distance alone
// leaves the zenith nearly unsampled (at the ground the first sky interval would span 51 deg of
// zenith angle); the blend keeps both ends resolved.

double ScatteringGrid::xOf(double r, double mu, bool ground) const {
  const double rho = std::sqrt(std::max((r - rb_) * (r + rb_), 0.0));
  const double mu_h = horizonMu(r);
  if (ground) {
    mu = std::min(mu, mu_h);
    const double dmin = r - rb_, dmax = rho;
    double xd;
    if (dmax - dmin < 1e-3) {
      xd = (mu + 1) / (1 + mu_h);  // at the ground every ground ray has length 0: linear in mu
    } else {
      // disc = r^2 (mu^2 - 1) + Rb^2, written with r^2 - Rb^2 from the altitude.
      const double disc = std::max(r * r * mu * mu - (r - rb_) * (r + rb_), 0.0);
      const double d = -r * mu - std::sqrt(disc);
      xd = (d - dmin) / (dmax - dmin);
    }
    const double xa = std::acos(std::clamp(-mu, -1.0, 1.0)) / std::acos(-mu_h);
    return std::clamp(distance_share_ * xd + (1 - distance_share_) * xa, 0.0, 1.0);
  }
  mu = std::max(mu, mu_h);
  const double dmin = rt_ - r, dmax = rho + H_;
  const double disc = std::max(r * r * mu * mu + (rt_ - r) * (rt_ + r), 0.0);
  const double d = std::max(-r * mu + std::sqrt(disc), 0.0);
  const double xd = (d - dmin) / (dmax - dmin);
  const double xa = std::acos(std::clamp(mu, -1.0, 1.0)) / std::acos(mu_h);
  return std::clamp(distance_share_ * xd + (1 - distance_share_) * xa, 0.0, 1.0);
}

double ScatteringGrid::muOfX(double r, double x, bool ground) const {
  // xOf is monotone in mu on each half (decreasing on the sky half, increasing on the ground
  // half): invert by bisection to round-off.
  const double mu_h = horizonMu(r);
  double lo = ground ? -1.0 : mu_h, hi = ground ? mu_h : 1.0;
  if (x <= 0) return ground ? -1.0 : 1.0;
  if (x >= 1) return mu_h;
  for (int it = 0; it < 100 && hi - lo > 1e-16; ++it) {
    const double m = 0.5 * (lo + hi);
    const double xm = xOf(r, m, ground);
    if ((xm < x) == ground) lo = m;
    else hi = m;
  }
  return 0.5 * (lo + hi);
}

double ScatteringGrid::mu(double r, size_t k) const {
  const double den = static_cast<double>(kh_ - 1);
  if (k < kh_) return muOfX(r, static_cast<double>(k) / den, true);
  return muOfX(r, 1.0 - static_cast<double>(k - kh_) / den, false);
}

double ScatteringGrid::elevationOfIndex(double f) const {
  if (f <= knee_) return e_min_ + (e_knee_ - e_min_) * f / knee_;
  const double day_nodes = static_cast<double>(ns_ - 1) - knee_;
  return e_knee_ + (kHalfPi - e_knee_) * std::pow((f - knee_) / day_nodes, power_);
}

double ScatteringGrid::muSCoordinate(double mu_s) const {
  const double e = std::asin(std::clamp(mu_s, -1.0, 1.0));
  if (e <= e_knee_) return knee_ * (e - e_min_) / (e_knee_ - e_min_);
  const double day_nodes = static_cast<double>(ns_ - 1) - knee_;
  return knee_ + day_nodes * std::pow(std::min((e - e_knee_) / (kHalfPi - e_knee_), 1.0), 1 / power_);
}

double ScatteringGrid::phiCoordinate(double cphi) const {
  return std::acos(std::clamp(cphi, -1.0, 1.0)) / std::numbers::pi * static_cast<double>(np_ - 1);
}

void ScatteringGrid::muSWeights(double mu_s, size_t& j0, double& u) const {
  const double f = std::abs(mu_s) < kTableLimit ? fromTable(mus_table_, mu_s) : muSCoordinate(mu_s);
  split(f, ns_, j0, u);
}

void ScatteringGrid::lookupRadiusMu(double r, double mu, bool ground, size_t& i0, double& ur,
                                    size_t& k0, double& ux) const {
  const double rho = std::sqrt(std::max((r - rb_) * (r + rb_), 0.0));
  split(rho / H_ * static_cast<double>(nr_ - 1), nr_, i0, ur);
  const double x = xOf(r, mu, ground);
  // Position within the half in node units, then the absolute k (mu increasing).
  const double den = static_cast<double>(kh_ - 1);
  const double k_lo = ground ? 0.0 : static_cast<double>(kh_);
  const double kf = std::clamp(ground ? x * den : k_lo + (1 - x) * den, k_lo, k_lo + den);
  k0 = std::min(static_cast<size_t>(kf), static_cast<size_t>(k_lo + den) - 1);
  ux = kf - static_cast<double>(k0);
}

void ScatteringGrid::lookupSunAzimuth(double mu, double mu_s, double nu, size_t& j0, double& us,
                                      size_t& l0, double& up) const {
  muSWeights(mu_s, j0, us);
  const double s = std::sqrt(std::max(1 - mu * mu, 0.0)) * std::sqrt(std::max(1 - mu_s * mu_s, 0.0));
  const double cphi = s > 1e-12 ? std::clamp((nu - mu * mu_s) / s, -1.0, 1.0) : 1.0;
  split(std::abs(cphi) < kTableLimit ? fromTable(phi_table_, cphi) : phiCoordinate(cphi), np_, l0, up);
}

}  // namespace sky::ref
