#pragma once
// irradiance_lut, CPU bake: the sky irradiance on a horizontal plane E_sky(h, mu_s) in
// W m^-2 nm^-1 (all orders, direct sun excluded, as shaders/atmosphere/irradiance_lut.comp
// stores it) at the texel centres of the GPU LUT (irradianceHMuSFromUv, lut_mapping.h), from the
// converged orders solver's irradiance() (16 x 24 Gauss-Legendre directions over the upper
// hemisphere per texel).
#include "scattering_orders.h"
#include "transmittance_lut.h"

namespace sky::ref {

LutImage bakeIrradianceLut(const ScatteringOrdersSolver& solver, int width, int height);

}  // namespace sky::ref
