// transmittance_lut's parameters (engine/src/atmosphere/transmittance_lut.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(TransmittanceLutParams, BLOCK_PASS)
  SKY_MEMBER(int, segments)  // Gauss-Legendre segments per smooth piece of a ray
SKY_END_BLOCK(TransmittanceLutParams, params)
