#pragma once
// sky_view_lut, CPU bake: for a camera at `altitude_m` (inside the atmosphere) and a sun at
// `sun_zenith` (radians), the radiance reaching the camera along each texel's view ray
// (lut_mapping.h: skyViewZenithAzimuthFromUv; azimuth from the sun's), W m^-2 sr^-1 nm^-1, all
// orders, without the sun disc, and for rays that end on the planet including the ground's
// reflection seen through the ray's transmittance, as shaders/atmosphere/sky_view_lut.comp
// stores it: exactly the orders solver's radiance() of the texel's ray.
#include "scattering_orders.h"
#include "transmittance_lut.h"

namespace sky::ref {

LutImage bakeSkyViewLut(const ScatteringOrdersSolver& solver, int width, int height, double altitude_m,
                        double sun_zenith);

}  // namespace sky::ref
