#include "reference_queries.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "extreme_table.h"
#include "reference/gauss_legendre.h"
#include "reference/geometry.h"

namespace sky::test {
namespace {

std::vector<ReferenceQuery> equirectHalf(double altitude, double sun, int w, int h, int columns) {
  std::vector<ReferenceQuery> q;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < columns; ++i) q.push_back({altitude, sun, 180.0 * (j + 0.5) / h, 360.0 * (i + 0.5) / w});
  }
  return q;
}

}  // namespace

std::vector<ReferenceQuery> accuracyQueries() {
  std::vector<ReferenceQuery> q;
  for (double alt : kAccuracyAltitudes) {
    for (double sun : kAccuracySunZeniths) {
      const auto part = equirectHalf(alt, sun, kAccuracyW, kAccuracyH, kAccuracyColumns);
      q.insert(q.end(), part.begin(), part.end());
    }
  }
  return q;
}

std::vector<ReferenceQuery> extremesQueries() {
  std::vector<ReferenceQuery> q;
  for (const ExtremeCase& c : kExtremeCases) {
    const auto part = equirectHalf(c.altitude_m, c.sun_zenith_deg, kExtremesW, kExtremesH, kExtremesW / 2);
    q.insert(q.end(), part.begin(), part.end());
  }
  return q;
}

std::vector<ReferenceQuery> twilightQueries() {
  std::vector<ReferenceQuery> q;
  for (double alt : kTwilightAltitudes) {
    for (double sun : kTwilightSunZeniths) {
      const auto part = equirectHalf(alt, sun, kTwilightW, kTwilightH, kTwilightW / 2);
      q.insert(q.end(), part.begin(), part.end());
    }
  }
  return q;
}

double limbPitchDeg(double bottom_radius_m, double altitude_m) {
  // The ray tangent to the sphere of radius R + kLimbAimM: elevation -acos((R + aim) / r).
  return -std::acos((bottom_radius_m + kLimbAimM) / (bottom_radius_m + altitude_m)) * 180.0 / std::numbers::pi;
}

std::vector<ReferenceQuery> limbQueries(double bottom_radius_m) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  auto dir = [](double zenith, double azimuth) {
    return std::array<double, 3>{std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth),
                                 std::cos(zenith)};
  };
  std::vector<ReferenceQuery> q;
  for (const LimbCase& c : kLimbCases) {
    const double pitch = limbPitchDeg(bottom_radius_m, c.altitude_m);
    // sceneCaptureView: forward from (zenith 90 - pitch, heading), right horizontal, up = right x forward.
    const auto f = dir((90.0 - pitch) * kDeg, c.heading_deg * kDeg);
    const std::array<double, 3> r{std::sin(c.heading_deg * kDeg), -std::cos(c.heading_deg * kDeg), 0.0};
    const std::array<double, 3> u{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    const double ty = std::tan(0.5 * c.fov_deg * kDeg), tx = ty * kLimbW / kLimbH;
    for (int j = 0; j < kLimbH; ++j) {    // image rows top to bottom
      for (int i = 0; i < kLimbW; ++i) {
        const double x = (2.0 * (i + 0.5) / kLimbW - 1.0) * tx, y = (1.0 - 2.0 * (j + 0.5) / kLimbH) * ty;
        std::array<double, 3> d{};
        for (int k = 0; k < 3; ++k) d[static_cast<size_t>(k)] = f[static_cast<size_t>(k)] + x * r[static_cast<size_t>(k)] + y * u[static_cast<size_t>(k)];
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double zenith = std::acos(std::clamp(d[2] / len, -1.0, 1.0)) / kDeg;
        double azimuth = std::atan2(d[1], d[0]) / kDeg;  // from the sun's azimuth (0)
        if (azimuth < 0) azimuth += 360.0;
        q.push_back({c.altitude_m, c.sun_zenith_deg, zenith, azimuth});
      }
    }
  }
  return q;
}

std::vector<ReferenceQuery> aerialQueries(const ref::Atmosphere& atm, const AerialCase& c) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double view_zenith = (90.0 - c.pitch_deg) * kDeg;
  const double azimuth = (c.heading_deg - c.sun_azimuth_deg) * kDeg;
  const double R = atm.bottom_radius_m, r0 = R + c.camera_altitude_m;
  const double mu = std::cos(view_zenith), mu_s = std::cos(c.sun_zenith_deg * kDeg);
  const double nu = mu * mu_s + std::sin(view_zenith) * std::sin(c.sun_zenith_deg * kDeg) * std::cos(azimuth);
  std::vector<ReferenceQuery> q = {{c.camera_altitude_m, c.sun_zenith_deg, view_zenith / kDeg, azimuth / kDeg}};
  for (double t : kAerialDistances) {
    // The point at distance t and the same ray's direction seen from there (view_ray.h: mu(t),
    // mu_s(t) = (r mu_s + t nu) / r(t), nu constant along the ray).
    const double r_t = ref::radiusAt(r0, mu, t);
    const double mu_t = ref::muAt(r0, mu, t);
    const double mu_s_t = (r0 * mu_s + t * nu) / r_t;
    const double sin_v = std::sqrt(std::max(0.0, 1 - mu_t * mu_t));
    const double sin_s = std::sqrt(std::max(0.0, 1 - mu_s_t * mu_s_t));
    const double cos_phi = std::clamp((nu - mu_t * mu_s_t) / (sin_v * sin_s), -1.0, 1.0);
    q.push_back({r_t - R, std::acos(mu_s_t) / kDeg, std::acos(mu_t) / kDeg, std::acos(cos_phi) / kDeg});
  }
  return q;
}

std::vector<LightingNode> lightingNodes() {
  const ref::GaussLegendreRule rule = ref::gaussLegendre(kLightingMu);
  std::vector<LightingNode> nodes;
  for (int half = 0; half < 2; ++half) {
    for (size_t i = 0; i < rule.x.size(); ++i) {
      // [-1, 1] -> [0, 1] (upper hemisphere) or [-1, 0] (lower): mu = (x + 1) / 2 - half.
      const double mu = 0.5 * (rule.x[i] + 1.0) - half;
      for (int k = 0; k < kLightingPhi; ++k) {
        // Each azimuth node stands for itself and its mirror image across the sun's plane.
        const double dphi = std::numbers::pi / kLightingPhi;
        nodes.push_back({mu, 180.0 * (k + 0.5) / kLightingPhi, 0.5 * rule.w[i] * 2.0 * dphi});
      }
    }
  }
  return nodes;
}

std::vector<ReferenceQuery> lightingQueries() {
  std::vector<ReferenceQuery> q;
  for (const LightingCase& c : kLightingCases) {
    for (const LightingNode& n : lightingNodes()) {
      q.push_back({c.altitude_m, c.sun_zenith_deg, std::acos(n.mu) * 180.0 / std::numbers::pi, n.phi_deg});
    }
  }
  return q;
}

std::vector<NamedQueries> allReferenceQuerySets(const ref::Atmosphere& earth) {
  return {{"sky-accuracy-earth", accuracyQueries()},
          {"lighting-earth", lightingQueries()},
          {"sky-extremes-earth", extremesQueries()},
          {"sky-twilight-earth", twilightQueries()},
          {"sky-limb-earth", limbQueries(earth.bottom_radius_m)},
          {"aerial-perspective-earth", aerialQueries(earth, AerialCase{})},
          {extremeCacheName("earth"), extremeAtmosphereQueries(extremeTable(), "earth")}};
}

}  // namespace sky::test
