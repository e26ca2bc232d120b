#pragma once
// transmittance_lut: the compute pass that fills T(r, mu) (shaders/atmosphere/transmittance_lut.comp)
// into an RGBA32F texture (optical depth in 16F visibly bands, DESIGN.md section 4). Reads the
// atmosphere block; writes AtmosphereLuts::transmittance.
namespace sky {
struct PassContext;
void runTransmittanceLut(PassContext& ctx);
}  // namespace sky
