#include "single_scattering.h"

#include <cmath>
#include <numbers>

#include "geometry.h"
#include "medium.h"
#include "sun_disc.h"
#include "transmittance.h"

namespace sky::ref {

Spectrum transmittanceToSpace(const Atmosphere& atm, double r, double mu) {
  const size_t nl = atm.wavelengths_nm.size();
  if (rayHitsGround(r, mu, atm.bottom_radius_m)) return Spectrum(nl, 0.0);
  double t_entry = 0, re = 0, mue = 0;
  if (!enterAtmosphere(r, mu, atm.top_radius_m, t_entry, re, mue)) return Spectrum(nl, 1.0);
  if (rayHitsGround(re, mue, atm.bottom_radius_m)) return Spectrum(nl, 0.0);
  return transmittanceToTop(atm, re, mue);
}

Spectrum sunTransmittanceOverDisc(const Atmosphere& atm, double r, double mu_s) {
  const size_t nl = atm.wavelengths_nm.size();
  Spectrum out(nl, 0.0);
  const double mu_h = horizonMu(r, atm.bottom_radius_m);
  averageOverSunDisc(mu_s, atm.sun_angular_radius_rad, mu_h, nl,
                     [&](double mu, double* v) {
                       const Spectrum t = transmittanceToSpace(atm, r, mu);
                       for (size_t l = 0; l < nl; ++l) v[l] = t[l];
                     },
                     out.data());
  return out;
}

Spectrum directIrradiance(const Atmosphere& atm, double r, double mu_s) {
  const size_t nl = atm.wavelengths_nm.size();
  Spectrum out(nl, 0.0);
  const double mu_h = horizonMu(r, atm.bottom_radius_m);
  averageOverSunDisc(mu_s, atm.sun_angular_radius_rad, mu_h, nl,
                     [&](double mu, double* v) {
                       const Spectrum t = transmittanceToSpace(atm, r, mu);
                       for (size_t l = 0; l < nl; ++l) v[l] = t[l] * std::max(mu, 0.0);
                     },
                     out.data());
  for (size_t l = 0; l < nl; ++l) out[l] *= atm.solar_irradiance[l];
  return out;
}

Spectrum singleScatteringAlongRay(const Atmosphere& atm, const ViewRay& ray,
                                  const std::vector<RayNode>& nodes,
                                  const std::vector<double>& total_column) {
  const size_t nl = atm.wavelengths_nm.size(), nc = atm.components.size();
  Spectrum L(nl, 0.0);
  if (!ray.in_atmosphere) return L;
  std::vector<double> phase(nc), rho(nc);
  for (size_t c = 0; c < nc; ++c) phase[c] = evalPhase(atm.components[c].phase, ray.nu);
  for (const RayNode& n : nodes) {
    componentDensitiesAtRadius(atm, n.r, rho.data());
    const Spectrum tau = opticalDepthFromColumns(atm, n.column);
    const Spectrum sun = sunTransmittanceOverDisc(atm, n.r, n.mu_s);
    for (size_t l = 0; l < nl; ++l) {
      double scatter = 0, emit = 0;
      for (size_t c = 0; c < nc; ++c) {
        scatter += rho[c] * atm.components[c].sigma_s[l] * phase[c];
        emit += rho[c] * atm.components[c].sigma_e[l];
      }
      L[l] += n.weight * std::exp(-tau[l]) *
              (scatter * atm.solar_irradiance[l] * sun[l] + emit);
    }
  }
  if (ray.hits_ground) {
    // Lambertian ground: radiance albedo/pi times the direct irradiance at the ground point.
    const double Rb = atm.bottom_radius_m;
    const double mu_s_g = std::clamp((ray.r * ray.mu_s + ray.length * ray.nu) / Rb, -1.0, 1.0);
    const Spectrum e = directIrradiance(atm, Rb, mu_s_g);
    const Spectrum tau = opticalDepthFromColumns(atm, total_column);
    for (size_t l = 0; l < nl; ++l)
      L[l] += std::exp(-tau[l]) * atm.ground_albedo[l] / std::numbers::pi * e[l];
  }
  return L;
}

OrderOneResult singleScattering(const Atmosphere& atm, const ViewQuery& q, const RayNodeOptions& opt) {
  const ViewRay ray = makeViewRay(atm, q);
  std::vector<double> total;
  const auto nodes = viewRayNodes(atm, ray, opt, total);
  OrderOneResult out;
  out.radiance = singleScatteringAlongRay(atm, ray, nodes, total);
  const size_t nl = atm.wavelengths_nm.size();
  out.transmittance.assign(nl, ray.in_atmosphere ? 0.0 : 1.0);
  if (ray.in_atmosphere && !ray.hits_ground) {
    const Spectrum tau = opticalDepthFromColumns(atm, total);
    for (size_t l = 0; l < nl; ++l) out.transmittance[l] = std::exp(-tau[l]);
  }
  return out;
}

}  // namespace sky::ref
