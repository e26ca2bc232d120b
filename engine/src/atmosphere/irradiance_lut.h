#pragma once
// irradiance_lut: sky irradiance on a horizontal plane E(h, mu_s) (shaders/atmosphere/irradiance_lut.comp),
// for the ground and for a host's ambient light. Reads the atmosphere block and the
// transmittance and multiple-scattering LUTs.
namespace sky {
struct PassContext;
void runIrradianceLut(PassContext& ctx);
}  // namespace sky
