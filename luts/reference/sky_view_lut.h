#pragma once
// sky_view_lut, CPU bake: for a camera at `altitude_m` (inside the atmosphere) and a sun at
// `sun_zenith` (radians), the radiance scattered towards the camera along each texel's view ray
// (lut_mapping.h: skyViewZenithAzimuthFromUv; azimuth from the sun's), W m^-2 sr^-1 nm^-1, all
// orders, without the sun disc and without the ground's reflection at the end of the ray, as
// shaders/atmosphere/sky_view_lut.comp stores it (the sky pass adds the ground).
//
// The orders solver's radiance() includes the ground: for a ray that hits it at x_g,
//   L = L_in + T(x, x_g) L_g(x_g),   L_g = (albedo / pi) (E_sun<T_sun mu_s> + E_sky,orders>=1).
// L_g is itself a solver answer, the radiance seen looking straight down from the ground at x_g
// (a ray of length 0: no in-scattering, T = 1, the same ground terms, the sun at mu_s(x_g)), so
//   L_in = radiance(q) - T(q) radiance(nadir at x_g)
// holds to rounding, with T(q) = exp(-tau) of the ray's exact column (view_ray.h) and mu_s(x_g)
// computed as the solver computes it. No piece of the solver is duplicated.
#include "scattering_orders.h"
#include "transmittance_lut.h"

namespace sky::ref {

LutImage bakeSkyViewLut(const ScatteringOrdersSolver& solver, int width, int height, double altitude_m,
                        double sun_zenith);

// In-scattering only (no ground term) along one view ray; the building block of the bake.
Spectrum inScatteredRadiance(const ScatteringOrdersSolver& solver, const ViewQuery& q);

}  // namespace sky::ref
