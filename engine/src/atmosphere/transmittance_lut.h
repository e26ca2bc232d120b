#pragma once
// transmittance_lut: the compute pass that fills the optical depth tau(r, mu) to the top
// (shaders/atmosphere/transmittance_lut.comp; T = exp(-tau)) into an RGBA32F texture (optical
// depth in 16F visibly bands, DESIGN.md section 4), then from it the transmittance to the sun
// averaged over its disc (shaders/atmosphere/sun_transmittance_lut.comp) at the same size. Reads
// the atmosphere block; writes AtmosphereLuts::transmittance and ::sun_transmittance.
namespace sky {
struct PassContext;
void runTransmittanceLut(PassContext& ctx);
}  // namespace sky
