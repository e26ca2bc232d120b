#pragma once
// sky_view_lut: per-view in-scattered radiance over all directions (shaders/atmosphere/sky_view_lut.comp).
// Reads the atmosphere and view blocks and the transmittance, multiple-scattering and
// irradiance LUTs.
namespace sky {
struct PassContext;
void runSkyViewLut(PassContext& ctx);
}  // namespace sky
