#pragma once
// Order 1 of the radiance (as in Bruneton 2017, a ground bounce counts as one order):
//   L1(x, w) = integral_0^d T(x, x_t) [ sum_c rho_c(x_t) (sigma_s,c p_c(nu) E_sun <T_sun(x_t)>
//                                        + sigma_e,c) ] dt
//            + T(x, x_g) (albedo / pi) E_sun <T_sun(x_g) max(mu_s', 0)>          (ray hits ground)
// with nu = cos(view, sun), <.> the average over the solar disc (sun_disc.h: exact where the disc
// is within 20 deg of the horizon, so the partial sun at sunset and the penumbra are resolved),
// and the phase function evaluated at the disc centre (over a disc of 0.0047 rad the phase of
// Cornette-Shanks g = 0.8 varies by < 3e-4 relative). Emission sigma_e is counted with order 1.
// Radiance excludes the direct solar disc. All transmittances are exact (adaptive quadrature).
#include <vector>

#include "atmosphere.h"
#include "view_ray.h"

namespace sky::ref {

// Transmittance from radius r (r >= bottom, may be above the top) along mu to space; 0 if the
// ray hits the ground.
Spectrum transmittanceToSpace(const Atmosphere& atm, double r, double mu);
// <T(r, mu')> over the solar disc centred at mu_s (occluded disc parts contribute 0).
Spectrum sunTransmittanceOverDisc(const Atmosphere& atm, double r, double mu_s);
// Direct solar irradiance on a horizontal plane at radius r: E_sun <T(r, mu') max(mu', 0)>.
Spectrum directIrradiance(const Atmosphere& atm, double r, double mu_s);

struct OrderOneResult {
  Spectrum radiance;       // W m^-2 sr^-1 nm^-1
  Spectrum transmittance;  // of the view ray to the top; 0 if it hits the ground
};

// L1 along a prepared ray and its nodes (columns from viewRayNodes).
Spectrum singleScatteringAlongRay(const Atmosphere& atm, const ViewRay& ray,
                                  const std::vector<RayNode>& nodes,
                                  const std::vector<double>& total_column);
OrderOneResult singleScattering(const Atmosphere& atm, const ViewQuery& q,
                                const RayNodeOptions& opt = {});

}  // namespace sky::ref
